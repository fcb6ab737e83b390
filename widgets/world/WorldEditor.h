#pragma once
#include <QObject>
#include <QPointF>

class QAction;
class QActionGroup;
class QMenu;
class QToolBar;
class QWidget;

namespace arbib {

class ArenaView;
class WorldDocument;

/// The world editor of the arena (Michel's world pane): a tool (select/move, add wall, brick,
/// lamp or cork) applied with the left mouse button in the arena while editing is on; drag
/// an object to move it, drag the robot to give it a new start pose; rotate, delete, toggle a
/// lamp (or double-click it). Every change is an undo command on the WorldDocument.
class WorldEditor : public QObject {
    Q_OBJECT
public:
    enum class Tool { Select, Wall, Brick, Lamp, Cork };
    /// Id used for the robot in selectedId().
    static constexpr int kRobotId = -1;

    WorldEditor(WorldDocument* doc, ArenaView* view, QObject* parent = nullptr);

    /// The editing actions (edit mode, tools, rotate, delete, lamp) for a toolbar or menu.
    void addActionsTo(QWidget* bar) const;
    QAction* editModeAction() const { return editMode_; }
    void setTool(Tool tool);
    Tool tool() const { return tool_; }
    int selectedId() const { return selected_; }
    void select(int id);

public slots:
    void rotateBy(double degrees);
    void deleteSelected();
    void toggleLamp();

    /// The world editor's mouse gestures, in world coordinates (m).
    void press(const QPointF& at, Qt::KeyboardModifiers modifiers);
    void drag(const QPointF& at);
    void release(const QPointF& at);
    void doubleClick(const QPointF& at);

private:
    int objectAt(const QPointF& at) const;
    bool robotAt(const QPointF& at) const;
    void updateActions();

    WorldDocument* doc_;
    ArenaView* view_;
    Tool tool_ = Tool::Select;
    int selected_ = 0;
    bool dragging_ = false;
    QPointF grabOffset_;
    int dragSerial_ = 0;

    QAction* editMode_ = nullptr;
    QActionGroup* tools_ = nullptr;
    QAction* rotateLeft_ = nullptr;
    QAction* rotateRight_ = nullptr;
    QAction* delete_ = nullptr;
    QAction* lamp_ = nullptr;
};

}  // namespace arbib
