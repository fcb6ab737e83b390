#include "mainwindow/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

#include "arena/ArenaView.h"
#include "network/NetworkJson.h"
#include "robot/RobotPanel.h"
#include "sim/SimulationRunner.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

namespace arbib {

MainWindow::MainWindow(const World& world, const Network& network, QWidget* parent)
    : QMainWindow(parent),
      runner_(new SimulationRunner(world, network, SimulationParams{}, this)),
      arena_(new ArenaView(this)),
      panel_(new RobotPanel) {
    setObjectName(QStringLiteral("MainWindow"));
    setCentralWidget(arena_);
    arena_->setWorld(runner_->simulation().world());
    worldName_ = world.name;

    createActions();
    createToolBar();
    createDock();
    createStatusBar();

    connect(runner_, &SimulationRunner::snapshotReady, this, &MainWindow::showSnapshot);
    connect(runner_, &SimulationRunner::runningChanged, this, &MainWindow::runningChanged);
    connect(runner_, &SimulationRunner::worldChanged, this, &MainWindow::showWorld);

    const int builtin = worldBox_->findData(world.name);
    if (builtin >= 0) {
        worldBox_->setCurrentIndex(builtin);
    } else {
        worldBox_->addItem(world.name.isEmpty() ? tr("(unnamed world)") : world.name);
        worldBox_->setCurrentIndex(worldBox_->count() - 1);
    }
    showSnapshot(runner_->snapshot());
    runningChanged(false);
    updateTitle();
    resize(1100, 760);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
    QStyle* st = style();
    runAction_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), tr("&Start"), this);
    runAction_->setCheckable(true);
    runAction_->setShortcut(Qt::Key_Space);
    runAction_->setToolTip(tr("Start or pause the simulation (Space)"));
    connect(runAction_, &QAction::toggled, this, &MainWindow::setRunning);

    stepAction_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), tr("S&tep"), this);
    stepAction_->setShortcut(Qt::Key_Period);
    stepAction_->setToolTip(tr("Advance one control step (.)"));
    connect(stepAction_, &QAction::triggered, this, &MainWindow::stepOnce);

    resetAction_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipBackward), tr("&Reset"), this);
    resetAction_->setShortcut(Qt::CTRL | Qt::Key_R);
    resetAction_->setToolTip(
        tr("Robot back to the start, network at rest, counters to zero (Ctrl+R)"));
    connect(resetAction_, &QAction::triggered, this, &MainWindow::reset);

    openNetworkAction_ =
        new QAction(st->standardIcon(QStyle::SP_DialogOpenButton), tr("Open &Network..."), this);
    openNetworkAction_->setShortcut(QKeySequence::Open);
    connect(openNetworkAction_, &QAction::triggered, this, &MainWindow::chooseNetworkFile);

    openWorldAction_ =
        new QAction(st->standardIcon(QStyle::SP_DirOpenIcon), tr("Open &World..."), this);
    openWorldAction_->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_O);
    connect(openWorldAction_, &QAction::triggered, this, &MainWindow::chooseWorldFile);

    auto* quit = new QAction(tr("&Quit"), this);
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    fitAction_ = new QAction(tr("&Fit to Window"), this);
    fitAction_->setShortcut(Qt::CTRL | Qt::Key_0);
    connect(fitAction_, &QAction::triggered, arena_, &ArenaView::fitToWindow);

    labelsAction_ = new QAction(tr("Show Sensor &Values"), this);
    labelsAction_->setCheckable(true);
    labelsAction_->setChecked(true);
    connect(labelsAction_, &QAction::toggled, arena_, &ArenaView::setSensorLabelsVisible);

    trailAction_ = new QAction(tr("Show &Trail"), this);
    trailAction_->setCheckable(true);
    trailAction_->setChecked(true);
    connect(trailAction_, &QAction::toggled, arena_, &ArenaView::setTrailVisible);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(openNetworkAction_);
    file->addAction(openWorldAction_);
    file->addSeparator();
    file->addAction(quit);

    QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
    sim->addAction(runAction_);
    sim->addAction(stepAction_);
    sim->addAction(resetAction_);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    view->addAction(fitAction_);
    view->addAction(labelsAction_);
    view->addAction(trailAction_);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    auto* aboutAction = new QAction(tr("&About ARBIB Workbench"), this);
    connect(aboutAction, &QAction::triggered, this, &MainWindow::about);
    help->addAction(aboutAction);
}

void MainWindow::createToolBar() {
    QToolBar* bar = addToolBar(tr("Simulation"));
    bar->setObjectName(QStringLiteral("simulationToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addAction(runAction_);
    bar->addAction(stepAction_);
    bar->addAction(resetAction_);
    bar->addSeparator();

    bar->addWidget(new QLabel(tr(" Speed "), bar));
    speedBox_ = new QComboBox(bar);
    speedBox_->setObjectName(QStringLiteral("speedBox"));
    speedBox_->setToolTip(tr("Simulated time per wall-clock second"));
    speedBox_->addItem(tr("Real time ×1"), 1.0);
    speedBox_->addItem(tr("×2"), 2.0);
    speedBox_->addItem(tr("×5"), 5.0);
    speedBox_->addItem(tr("×10"), 10.0);
    speedBox_->addItem(tr("×50"), 50.0);
    speedBox_->addItem(tr("As fast as possible"), SimulationRunner::kAsFastAsPossible);
    connect(speedBox_, &QComboBox::currentIndexChanged, this, &MainWindow::speedChosen);
    bar->addWidget(speedBox_);
    bar->addSeparator();

    bar->addWidget(new QLabel(tr(" World "), bar));
    worldBox_ = new QComboBox(bar);
    worldBox_->setObjectName(QStringLiteral("worldBox"));
    worldBox_->setToolTip(tr("Built-in worlds, and the world files opened so far"));
    worldBox_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (const QString& name : builtinWorldNames()) worldBox_->addItem(name, name);
    connect(worldBox_, &QComboBox::activated, this, &MainWindow::worldChosen);
    bar->addWidget(worldBox_);
    bar->addAction(openWorldAction_);
    bar->addSeparator();
    bar->addAction(openNetworkAction_);
}

void MainWindow::createDock() {
    auto* dock = new QDockWidget(tr("Robot"), this);
    dock->setObjectName(QStringLiteral("robotDock"));
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(panel_);
    dock->setWidget(scroll);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    if (QMenu* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"))) {
        view->addSeparator();
        view->addAction(dock->toggleViewAction());
    }
}

void MainWindow::createStatusBar() {
    auto makeLabel = [this](const char* name) {
        auto* label = new QLabel(this);
        label->setObjectName(QString::fromLatin1(name));
        label->setContentsMargins(6, 0, 6, 0);
        statusBar()->addPermanentWidget(label);
        return label;
    };
    stateLabel_ = makeLabel("stateLabel");
    stepLabel_ = makeLabel("stepLabel");
    timeLabel_ = makeLabel("timeLabel");
    collisionLabel_ = makeLabel("collisionLabel");
}

bool MainWindow::openNetwork(const QString& path) {
    try {
        const Network net = readNetworkFile(path);
        runner_->setNetwork(net);
    } catch (const InputError& e) {
        QMessageBox::critical(this, tr("Cannot open the network"), e.message());
        return false;
    } catch (const std::exception& e) {
        QMessageBox::critical(this, tr("Cannot open the network"),
                              tr("%1: %2").arg(path, QString::fromLocal8Bit(e.what())));
        return false;
    }
    setNetworkSourceName(QFileInfo(path).fileName());
    statusBar()->showMessage(tr("Network loaded from %1").arg(path), 5000);
    return true;
}

bool MainWindow::openWorld(const QString& nameOrPath) {
    World world;
    try {
        world = loadWorld(nameOrPath);
    } catch (const InputError& e) {
        QMessageBox::critical(this, tr("Cannot open the world"), e.message());
        selectWorldInChooser(worldName_, QString());
        return false;
    }
    const bool builtin = builtinWorldNames().contains(nameOrPath);
    const QString label = builtin ? nameOrPath : QFileInfo(nameOrPath).fileName();
    worldName_ = label;
    runner_->setWorld(world);
    selectWorldInChooser(label, nameOrPath);
    updateTitle();
    return true;
}

void MainWindow::setNetworkSourceName(const QString& name) {
    networkName_ = name;
    updateTitle();
}

void MainWindow::selectWorldInChooser(const QString& label, const QString& nameOrPath) {
    int index = nameOrPath.isEmpty() ? worldBox_->findText(label) : worldBox_->findData(nameOrPath);
    if (index < 0 && !nameOrPath.isEmpty()) {
        worldBox_->addItem(label, nameOrPath);
        worldBox_->setItemData(worldBox_->count() - 1, nameOrPath, Qt::ToolTipRole);
        index = worldBox_->count() - 1;
    }
    if (index >= 0)
        worldBox_->setCurrentIndex(index);
}

void MainWindow::setRunning(bool running) {
    runner_->setRunning(running);
}
void MainWindow::stepOnce() {
    runner_->stepOnce();
}
void MainWindow::reset() {
    runner_->reset();
}

void MainWindow::chooseNetworkFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Network"), QString(),
                                                      tr("ARBIB networks (*.json);;All files (*)"));
    if (!path.isEmpty())
        openNetwork(path);
}

void MainWindow::chooseWorldFile() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open World"), QString(),
        tr("Worlds (*.json *.world);;ARBIB worlds (*.json);;Khepera Simulator worlds (*.world);;"
           "All files (*)"));
    if (!path.isEmpty())
        openWorld(path);
}

void MainWindow::worldChosen(int index) {
    const QString nameOrPath = worldBox_->itemData(index).toString();
    if (!nameOrPath.isEmpty())
        openWorld(nameOrPath);
}

void MainWindow::speedChosen(int index) {
    runner_->setSpeed(speedBox_->itemData(index).toDouble());
}

void MainWindow::showSnapshot(const ArenaSnapshot& s) {
    arena_->setSnapshot(s);
    panel_->setSnapshot(s);
    stepLabel_->setText(tr("Step %1").arg(s.step));
    timeLabel_->setText(tr("t = %1 s").arg(s.timeS, 0, 'f', 2));
    collisionLabel_->setText(s.contacts > 0
                                 ? tr("Collisions: %1 steps (touching)").arg(s.collisionSteps)
                                 : tr("Collisions: %1 steps").arg(s.collisionSteps));
}

void MainWindow::runningChanged(bool running) {
    const QSignalBlocker block(runAction_);
    runAction_->setChecked(running);
    runAction_->setText(running ? tr("&Pause") : tr("&Start"));
    runAction_->setIcon(
        style()->standardIcon(running ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    stateLabel_->setText(running ? tr("Running") : tr("Paused"));
}

void MainWindow::showWorld(const World& world) {
    arena_->setWorld(world);
}

void MainWindow::updateTitle() {
    QString title = tr("ARBIB Workbench");
    if (!worldName_.isEmpty())
        title += tr(" — world %1").arg(worldName_);
    if (!networkName_.isEmpty())
        title += tr(" — network %1").arg(networkName_);
    setWindowTitle(title);
}

void MainWindow::about() {
    QMessageBox::about(
        this, tr("About ARBIB Workbench"),
        tr("<p><b>ARBIB Workbench</b> %1</p><p>Evolves, runs and shows spiking nervous systems for "
           "a simulated Khepera robot, after French &amp; Damper, GECCO 2001, in the spirit of "
           "Michel's Khepera Simulator.</p>")
            .arg(QApplication::applicationVersion()));
}

}  // namespace arbib
