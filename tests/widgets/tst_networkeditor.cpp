// The network diagram editor: every edit is an undo command on the core model, undo/redo
// restores the network exactly, the diagram shows the model after every command, drags merge
// into one undo step, and exports write real files.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGraphicsView>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "network/DiagramItems.h"
#include "network/DiagramScene.h"
#include "network/NetworkCommands.h"
#include "network/NetworkDocument.h"
#include "network/NetworkEditor.h"
#include "network/NetworkJson.h"
#include "network/PropertyPanel.h"

using namespace arbib;

namespace {

Network figure2() {
    return readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
}

/// The diagram has one item per neuron and per neuron-to-neuron synapse of the model, each
/// drawn where the model (or the automatic layout) puts it and with the synapse's sign.
void checkDiagramMatches(const DiagramScene& scene, const Network& net) {
    QCOMPARE(scene.neuronItemCount(), static_cast<int>(net.neurons().size()));
    int drawn = 0;
    for (const Synapse& s : net.synapses()) {
        if (s.postSynapse)
            continue;
        ++drawn;
        const SynapseItem* item = scene.synapseItem(s.id);
        QVERIFY2(item, qPrintable(QStringLiteral("synapse %1 not drawn").arg(s.id)));
        QCOMPARE(item->preItem()->neuronId(), s.pre);
        QCOMPARE(item->postItem()->neuronId(), s.post);
        QCOMPARE(item->weightMv(), s.weightMv);
    }
    QCOMPARE(scene.synapseItemCount(), drawn);
    for (const Neuron& n : net.neurons()) {
        const NeuronItem* item = scene.neuronItem(n.id);
        QVERIFY(item);
        QCOMPARE(int(item->kind()), int(n.kind));
        if (n.diagramX && n.diagramY)
            QCOMPARE(item->pos(), QPointF(*n.diagramX, *n.diagramY));
    }
}

}  // namespace

class TestNetworkEditor : public QObject {
    Q_OBJECT
private slots:
    void editSequenceUndoRedoRestoresExactly();
    void diagramFollowsEveryCommand();
    void dragsMergeIntoOneStep();
    void propertyPanelEditsAreCommands();
    void connectByDragAddsASynapse();
    void exportsPngAndSvg();
    void openAndSaveRoundTrip();
};

void TestNetworkEditor::editSequenceUndoRedoRestoresExactly() {
    NetworkDocument doc;
    doc.reset(figure2());
    NetworkEditor editor(&doc);
    QUndoStack* undo = doc.undoStack();
    std::vector<Network> states{doc.network()};

    Neuron sensory;
    sensory.kind = NeuronKind::Sensory;
    sensory.sensor = SensorType::Light;
    sensory.sensorPosition = 5;
    sensory.mode = SensorMode::Inverse;
    const int a = editor.addNeuron(sensory);
    states.push_back(doc.network());
    Neuron reflex;
    reflex.kind = NeuronKind::Reflex;
    const int b = editor.addNeuron(reflex);
    states.push_back(doc.network());
    Synapse s;
    s.pre = a;
    s.post = b;
    s.weightMv = -12.5;
    s.delaySteps = 3;
    undo->push(new AddSynapseCommand(&doc, s));
    states.push_back(doc.network());
    const Synapse before = doc.network().synapses().front();
    Synapse after = before;
    after.weightMv = 42.0;
    after.delaySteps = 2;
    undo->push(new ChangeSynapseCommand(&doc, before, after));
    states.push_back(doc.network());
    const Neuron nBefore = doc.network().neurons().front();
    Neuron nAfter = nBefore;
    nAfter.params.thresholdMv = -50.0;
    nAfter.label = QStringLiteral("edited");
    undo->push(new ChangeNeuronCommand(&doc, nBefore, nAfter));
    states.push_back(doc.network());
    // Delete a neuron in the middle of the list that has synapses attached.
    const int victim = doc.network().neurons()[1].id;
    undo->push(new RemoveCommand(&doc, {victim}, {}));
    states.push_back(doc.network());
    QVERIFY(!doc.network().findNeuron(victim));

    for (int i = static_cast<int>(states.size()) - 2; i >= 0; --i) {
        undo->undo();
        QVERIFY2(doc.network() == states[static_cast<std::size_t>(i)],
                 qPrintable(QStringLiteral("undo to state %1 differs").arg(i)));
        checkDiagramMatches(*editor.scene(), doc.network());
    }
    QVERIFY(doc.network() == figure2());
    for (std::size_t i = 1; i < states.size(); ++i) {
        undo->redo();
        QVERIFY2(doc.network() == states[i],
                 qPrintable(QStringLiteral("redo to state %1 differs").arg(i)));
        checkDiagramMatches(*editor.scene(), doc.network());
    }
}

void TestNetworkEditor::diagramFollowsEveryCommand() {
    NetworkDocument doc;
    doc.reset(figure2());
    DiagramScene scene(&doc);
    checkDiagramMatches(scene, doc.network());
    Neuron inter;
    const int id = [&] {
        auto* cmd = new AddNeuronCommand(&doc, inter);
        doc.undoStack()->push(cmd);
        return cmd->neuronId();
    }();
    checkDiagramMatches(scene, doc.network());
    QVERIFY(scene.neuronItem(id));
    const int motor = doc.network().neurons().front().id;
    Synapse s;
    s.pre = id;
    s.post = motor;
    s.weightMv = -30.0;
    doc.undoStack()->push(new AddSynapseCommand(&doc, s));
    checkDiagramMatches(scene, doc.network());
    const SynapseItem* item = scene.synapseItem(doc.network().synapses().back().id);
    QVERIFY(item);
    QCOMPARE(item->color(), QColor(210, 40, 40));  // inhibitory: red
    doc.undoStack()->push(new RemoveCommand(&doc, {id}, {}));
    checkDiagramMatches(scene, doc.network());
    QVERIFY(!scene.neuronItem(id));
    doc.undoStack()->undo();
    checkDiagramMatches(scene, doc.network());
    QVERIFY(scene.neuronItem(id));
}

void TestNetworkEditor::dragsMergeIntoOneStep() {
    NetworkDocument doc;
    doc.reset(figure2());
    const Network original = doc.network();
    DiagramScene scene(&doc);
    const int id = original.neurons().front().id;
    // A drag pushes one command per mouse move with the same serial; they merge.
    for (int step = 1; step <= 5; ++step) {
        MoveNeuronsCommand::Moves moves;
        const Neuron* n = doc.network().findNeuron(id);
        moves[id] = {DiagramPosition{n->diagramX, n->diagramY},
                     DiagramPosition{10.0 * step, 20.0 * step}};
        doc.undoStack()->push(new MoveNeuronsCommand(&doc, moves, 7));
        QCOMPARE(scene.neuronItem(id)->pos(), QPointF(10.0 * step, 20.0 * step));
    }
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(*doc.network().findNeuron(id)->diagramX, 50.0);
    doc.undoStack()->undo();
    QVERIFY(doc.network() == original);
    // A second drag is a separate step.
    MoveNeuronsCommand::Moves moves;
    moves[id] = {DiagramPosition{}, DiagramPosition{1.0, 2.0}};
    doc.undoStack()->push(new MoveNeuronsCommand(&doc, moves, 8));
    QCOMPARE(doc.undoStack()->count(), 1);  // the undone one was dropped
    QCOMPARE(doc.undoStack()->index(), 1);
}

void TestNetworkEditor::propertyPanelEditsAreCommands() {
    NetworkDocument doc;
    doc.reset(figure2());
    NetworkEditor editor(&doc);
    const Network original = doc.network();
    const Synapse s = original.synapses().front();
    editor.propertyPanel()->showItem(0, s.id);
    editor.propertyPanel()->weightBox()->setValue(-7.25);
    editor.propertyPanel()->delayBox()->setValue(4);
    QCOMPARE(doc.network().findSynapse(s.id)->weightMv, -7.25);
    QCOMPARE(doc.network().findSynapse(s.id)->delaySteps, 4);
    QCOMPARE(doc.undoStack()->count(), 1);  // consecutive edits of one synapse merge
    doc.undoStack()->undo();
    QVERIFY(doc.network() == original);
    QCOMPARE(editor.propertyPanel()->weightBox()->value(), s.weightMv);  // the panel follows

    const Neuron* sensory = nullptr;
    for (const Neuron& n : original.neurons())
        if (n.kind == NeuronKind::Sensory)
            sensory = &n;
    QVERIFY(sensory);
    editor.propertyPanel()->showItem(sensory->id, 0);
    QComboBox* mode = editor.propertyPanel()->modeBox();
    const int other = mode->currentIndex() == 0 ? 1 : 0;
    mode->setCurrentIndex(other);
    emit mode->activated(other);
    QVERIFY(doc.network().findNeuron(sensory->id)->mode != sensory->mode);
    doc.undoStack()->undo();
    QVERIFY(doc.network() == original);
}

void TestNetworkEditor::connectByDragAddsASynapse() {
    NetworkDocument doc;
    doc.reset(figure2());
    NetworkEditor editor(&doc);
    editor.resize(800, 500);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    editor.fitDiagram();
    const int from = doc.network().neurons().front().id;
    const int to = doc.network().neurons().back().id;
    QGraphicsView* view = editor.view();
    const QPoint a = view->mapFromScene(editor.scene()->neuronItem(from)->pos());
    const QPoint b = view->mapFromScene(editor.scene()->neuronItem(to)->pos());
    const std::size_t before = doc.network().synapses().size();
    QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::ShiftModifier, a);
    QMouseEvent move(QEvent::MouseMove, b, view->viewport()->mapToGlobal(b), Qt::NoButton,
                     Qt::LeftButton, Qt::ShiftModifier);
    QApplication::sendEvent(view->viewport(), &move);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::ShiftModifier, b);
    QCOMPARE(doc.network().synapses().size(), before + 1);
    const Synapse& s = doc.network().synapses().back();
    QCOMPARE(s.pre, from);
    QCOMPARE(s.post, to);
    QVERIFY(editor.scene()->synapseItem(s.id));
}

void TestNetworkEditor::exportsPngAndSvg() {
    NetworkDocument doc;
    doc.reset(figure2());
    NetworkEditor editor(&doc);
    QTemporaryDir dir;
    QString error;
    const QString png = dir.filePath(QStringLiteral("d.png"));
    const QString svg = dir.filePath(QStringLiteral("d.svg"));
    QVERIFY2(editor.exportFile(png, &error), qPrintable(error));
    QVERIFY2(editor.exportFile(svg, &error), qPrintable(error));
    QImage image(png);
    QVERIFY(image.width() > 200 && image.height() > 200);
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.size() > 2000);
    QVERIFY(!editor.exportFile(dir.filePath(QStringLiteral("missing/x.png")), &error));
    QVERIFY(error.contains(QStringLiteral("missing")));
}

void TestNetworkEditor::openAndSaveRoundTrip() {
    NetworkDocument doc;
    NetworkEditor editor(&doc);
    QString error;
    QVERIFY(editor.openFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"),
                            &error));
    QVERIFY(doc.network() == figure2());
    editor.scene()->autoLayout();
    QVERIFY(doc.isModified());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("n.json"));
    QVERIFY2(editor.saveFile(path, &error), qPrintable(error));
    QVERIFY(!doc.isModified());
    QVERIFY(readNetworkFile(path) == doc.network());
    QVERIFY(!editor.openFile(dir.filePath(QStringLiteral("none.json")), &error));
    QVERIFY(error.contains(QStringLiteral("none.json")));
}

QTEST_MAIN(TestNetworkEditor)
#include "tst_networkeditor.moc"
