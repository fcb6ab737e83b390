#include "world/WorldEditor.h"

#include <QAction>
#include <QActionGroup>
#include <QPolygonF>
#include <QUndoStack>
#include <QWidget>
#include <algorithm>
#include <cmath>

#include "arena/ArenaView.h"
#include "robot/Khepera.h"
#include "world/WorldCommands.h"
#include "world/WorldDocument.h"

namespace arbib {

namespace {
constexpr double kPi = 3.14159265358979323846;

QPolygonF outline(const WorldObject& o) {
    const double c = std::cos(o.angle), s = std::sin(o.angle);
    const double hl = o.length / 2.0, hw = o.width / 2.0;
    QPolygonF poly;
    for (const auto& [u, v] : {std::pair{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}})
        poly << QPointF(o.x + c * u - s * v, o.y + s * u + c * v);
    return poly;
}

/// Keeps a centre inside the arena (objects must lie within it to validate).
QPointF clampInside(const World& w, const WorldObject& o, QPointF p) {
    const double r = 0.5 * std::hypot(o.length, o.width);
    const double mx = std::min(r, w.width / 2.0), my = std::min(r, w.height / 2.0);
    return {std::clamp(p.x(), mx, w.width - mx), std::clamp(p.y(), my, w.height - my)};
}
}  // namespace

WorldEditor::WorldEditor(WorldDocument* doc, ArenaView* view, QObject* parent)
    : QObject(parent), doc_(doc), view_(view) {
    editMode_ = new QAction(tr("&Edit World"), this);
    editMode_->setCheckable(true);
    editMode_->setToolTip(
        tr("Edit the world with the mouse: add, move, rotate and delete objects, drag the "
           "robot (right button pans)"));
    connect(editMode_, &QAction::toggled, view_, &ArenaView::setEditing);
    connect(editMode_, &QAction::toggled, this, &WorldEditor::updateActions);

    tools_ = new QActionGroup(this);
    const std::pair<Tool, QString> toolList[] = {
        {Tool::Select, tr("Select")}, {Tool::Wall, tr("Wall")},  {Tool::Brick, tr("Brick")},
        {Tool::Lamp, tr("Lamp")},     {Tool::Cork, tr("Cork")}};
    for (const auto& [t, text] : toolList) {
        QAction* a = tools_->addAction(text);
        a->setCheckable(true);
        a->setData(static_cast<int>(t));
        a->setChecked(t == Tool::Select);
        const Tool tool = t;
        connect(a, &QAction::triggered, this, [this, tool] { setTool(tool); });
    }
    rotateLeft_ = new QAction(tr("Turn Left 15°"), this);
    rotateLeft_->setShortcut(Qt::Key_BracketLeft);
    connect(rotateLeft_, &QAction::triggered, this, [this] { rotateBy(15.0); });
    rotateRight_ = new QAction(tr("Turn Right 15°"), this);
    rotateRight_->setShortcut(Qt::Key_BracketRight);
    connect(rotateRight_, &QAction::triggered, this, [this] { rotateBy(-15.0); });
    delete_ = new QAction(tr("Delete Object"), this);
    delete_->setShortcut(Qt::Key_Backspace);
    connect(delete_, &QAction::triggered, this, &WorldEditor::deleteSelected);
    lamp_ = new QAction(tr("Lamp On/Off"), this);
    connect(lamp_, &QAction::triggered, this, &WorldEditor::toggleLamp);

    connect(view_, &ArenaView::worldPressed, this, &WorldEditor::press);
    connect(view_, &ArenaView::worldDragged, this, &WorldEditor::drag);
    connect(view_, &ArenaView::worldReleased, this, &WorldEditor::release);
    connect(view_, &ArenaView::worldDoubleClicked, this, &WorldEditor::doubleClick);
    connect(doc_, &WorldDocument::replaced, this, [this] { select(0); });
    connect(doc_, &WorldDocument::objectsEdited, this, [this] {
        if (selected_ > 0 && !doc_->world().find(selected_))
            select(0);
        updateActions();
    });
    updateActions();
}

void WorldEditor::addActionsTo(QWidget* bar) const {
    bar->addAction(editMode_);
    for (QAction* a : tools_->actions()) bar->addAction(a);
    for (QAction* a : {rotateLeft_, rotateRight_, lamp_, delete_}) bar->addAction(a);
}

void WorldEditor::setTool(Tool tool) {
    tool_ = tool;
    for (QAction* a : tools_->actions()) a->setChecked(a->data().toInt() == static_cast<int>(tool));
    if (!editMode_->isChecked())
        editMode_->setChecked(true);
}

void WorldEditor::select(int id) {
    selected_ = id;
    view_->setSelectedObject(id > 0 ? id : 0);
    updateActions();
}

void WorldEditor::updateActions() {
    const bool on = editMode_->isChecked();
    for (QAction* a : tools_->actions()) a->setEnabled(on);
    const WorldObject* o = selected_ > 0 ? doc_->world().find(selected_) : nullptr;
    rotateLeft_->setEnabled(on && (o || selected_ == kRobotId));
    rotateRight_->setEnabled(on && (o || selected_ == kRobotId));
    delete_->setEnabled(on && o);
    lamp_->setEnabled(on && o && o->kind == ObjectKind::Lamp);
}

int WorldEditor::objectAt(const QPointF& at) const {
    const auto& objects = doc_->world().objects;
    for (auto it = objects.rbegin(); it != objects.rend(); ++it)
        if (outline(*it).containsPoint(at, Qt::OddEvenFill))
            return it->id;
    return 0;
}

bool WorldEditor::robotAt(const QPointF& at) const {
    const Pose& p = view_->snapshot().pose;
    return std::hypot(at.x() - p.x, at.y() - p.y) <= KheperaParams{}.radius;
}

void WorldEditor::press(const QPointF& at, Qt::KeyboardModifiers) {
    ++dragSerial_;
    dragging_ = false;
    if (tool_ != Tool::Select) {
        const ObjectKind kind = tool_ == Tool::Wall    ? ObjectKind::Wall
                                : tool_ == Tool::Brick ? ObjectKind::Brick
                                : tool_ == Tool::Lamp  ? ObjectKind::Lamp
                                                       : ObjectKind::Cork;
        WorldObject o;
        o.kind = kind;
        const ObjectSize size = defaultSize(kind);
        o.length = kind == ObjectKind::Wall ? 0.2 : size.length;
        o.width = kind == ObjectKind::Wall ? 0.01 : size.width;
        const QPointF c = clampInside(doc_->world(), o, at);
        o.x = c.x();
        o.y = c.y();
        auto* cmd = new AddObjectCommand(doc_, o);
        doc_->undoStack()->push(cmd);
        select(cmd->objectId());
        grabOffset_ = QPointF();
        dragging_ = true;
        ++dragSerial_;
        return;
    }
    if (robotAt(at)) {
        select(kRobotId);
        const Pose& p = view_->snapshot().pose;
        grabOffset_ = QPointF(p.x, p.y) - at;
        dragging_ = true;
        return;
    }
    const int id = objectAt(at);
    select(id);
    if (const WorldObject* o = doc_->world().find(id)) {
        grabOffset_ = QPointF(o->x, o->y) - at;
        dragging_ = true;
    }
}

void WorldEditor::drag(const QPointF& at) {
    if (!dragging_)
        return;
    const QPointF target = at + grabOffset_;
    if (selected_ == kRobotId) {
        const World& w = doc_->world();
        const double r = KheperaParams{}.radius;
        Pose to = view_->snapshot().pose;
        to.x = std::clamp(target.x(), r, w.width - r);
        to.y = std::clamp(target.y(), r, w.height - r);
        doc_->undoStack()->push(
            new SetRobotStartCommand(doc_, w.robotStart, to, dragSerial_));
        return;
    }
    const WorldObject* o = doc_->world().find(selected_);
    if (!o)
        return;
    WorldObject moved = *o;
    const QPointF c = clampInside(doc_->world(), moved, target);
    moved.x = c.x();
    moved.y = c.y();
    if (moved.x != o->x || moved.y != o->y)
        doc_->undoStack()->push(new ChangeObjectCommand(doc_, *o, moved, dragSerial_));
}

void WorldEditor::release(const QPointF& at) {
    drag(at);
    dragging_ = false;
}

void WorldEditor::doubleClick(const QPointF& at) {
    const int id = objectAt(at);
    const WorldObject* o = doc_->world().find(id);
    if (o && o->kind == ObjectKind::Lamp) {
        select(id);
        toggleLamp();
    }
}

void WorldEditor::rotateBy(double degrees) {
    const double rad = degrees * kPi / 180.0;
    if (selected_ == kRobotId) {
        Pose to = doc_->world().robotStart;
        to.theta = std::remainder(view_->snapshot().pose.theta + rad, 2.0 * kPi);
        to.x = view_->snapshot().pose.x;
        to.y = view_->snapshot().pose.y;
        doc_->undoStack()->push(new SetRobotStartCommand(doc_, doc_->world().robotStart, to));
        return;
    }
    const WorldObject* o = doc_->world().find(selected_);
    if (!o)
        return;
    WorldObject turned = *o;
    turned.angle = std::remainder(o->angle + rad, 2.0 * kPi);
    const QPointF c = clampInside(doc_->world(), turned, QPointF(turned.x, turned.y));
    turned.x = c.x();
    turned.y = c.y();
    doc_->undoStack()->push(new ChangeObjectCommand(doc_, *o, turned));
}

void WorldEditor::deleteSelected() {
    if (selected_ > 0 && doc_->world().find(selected_))
        doc_->undoStack()->push(new RemoveObjectCommand(doc_, selected_));
}

void WorldEditor::toggleLamp() {
    const WorldObject* o = doc_->world().find(selected_);
    if (!o || o->kind != ObjectKind::Lamp)
        return;
    WorldObject lamp = *o;
    lamp.lampOn = !lamp.lampOn;
    doc_->undoStack()->push(new ChangeObjectCommand(doc_, *o, lamp));
}

}  // namespace arbib
