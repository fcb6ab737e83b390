// The world editor: adding, moving, turning, toggling and deleting objects and moving the
// robot are undo commands; undo restores the world exactly; the running simulation sees
// the edited world.
#include <QAction>
#include <QTest>
#include <QUndoStack>

#include "arena/ArenaView.h"
#include "mainwindow/MainWindow.h"
#include "sim/SimulationRunner.h"
#include "world/BuiltinWorlds.h"
#include "world/WorldDocument.h"
#include "world/WorldEditor.h"

using namespace arbib;

class TestWorldEditor : public QObject {
    Q_OBJECT
private slots:
    void editsUndoExactly();
    void robotDragMovesTheRobot();
    void sensorDisplayCycles();
};

void TestWorldEditor::editsUndoExactly() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), Network{});
    WorldDocument& doc = w.worldDocument();
    WorldEditor& editor = w.worldEditor();
    const World original = doc.world();
    editor.editModeAction()->setChecked(true);
    QVERIFY(w.arenaView().isEditing());

    editor.setTool(WorldEditor::Tool::Lamp);
    editor.press(QPointF(0.5, 0.7), Qt::NoModifier);
    editor.release(QPointF(0.5, 0.7));
    QCOMPARE(doc.world().objects.size(), original.objects.size() + 1);
    const WorldObject lamp = doc.world().objects.back();
    QVERIFY(lamp.kind == ObjectKind::Lamp);
    QCOMPARE(w.runner().simulation().world().objects.size(), doc.world().objects.size());

    editor.setTool(WorldEditor::Tool::Select);
    editor.press(QPointF(0.5, 0.7), Qt::NoModifier);
    QCOMPARE(editor.selectedId(), lamp.id);
    editor.drag(QPointF(0.55, 0.72));
    editor.drag(QPointF(0.6, 0.75));
    editor.release(QPointF(0.6, 0.75));
    QCOMPARE(doc.world().find(lamp.id)->x, lamp.x + 0.1);
    const int afterDrag = doc.undoStack()->count();
    QCOMPARE(afterDrag, 2);  // add + one merged drag
    editor.rotateBy(15.0);
    editor.toggleLamp();
    QVERIFY(!doc.world().find(lamp.id)->lampOn);
    editor.deleteSelected();
    QVERIFY(!doc.world().find(lamp.id));
    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    QVERIFY(doc.world() == original);
    QVERIFY(w.runner().simulation().world() == original);
}

void TestWorldEditor::robotDragMovesTheRobot() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), Network{});
    WorldEditor& editor = w.worldEditor();
    editor.editModeAction()->setChecked(true);
    const Pose start = w.runner().simulation().robot().pose();
    editor.press(QPointF(start.x, start.y), Qt::NoModifier);
    QCOMPARE(editor.selectedId(), WorldEditor::kRobotId);
    editor.drag(QPointF(0.6, 0.2));
    editor.release(QPointF(0.6, 0.2));
    const Pose now = w.runner().simulation().robot().pose();
    QVERIFY(std::hypot(now.x - 0.6, now.y - 0.2) < 0.03);
    QVERIFY(std::hypot(w.worldDocument().world().robotStart.x - 0.6,
                       w.worldDocument().world().robotStart.y - 0.2) < 1e-9);
    w.worldDocument().undoStack()->undo();
    QCOMPARE(w.worldDocument().world().robotStart.x, start.x);
}

void TestWorldEditor::sensorDisplayCycles() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), Network{});
    using D = ArenaView::SensorDisplay;
    QVERIFY(w.arenaView().sensorDisplay() == D::Distance);
    w.cycleSensorDisplay();
    QVERIFY(w.arenaView().sensorDisplay() == D::Light);
    w.cycleSensorDisplay();
    QVERIFY(w.arenaView().sensorDisplay() == D::None);
    w.cycleSensorDisplay();
    QVERIFY(w.arenaView().sensorDisplay() == D::Distance);
}

QTEST_MAIN(TestWorldEditor)
#include "tst_worldeditor.moc"
