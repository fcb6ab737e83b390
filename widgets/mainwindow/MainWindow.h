#pragma once
#include <QMainWindow>

#include "arena/ArenaSnapshot.h"
#include "network/Network.h"
#include "world/World.h"

class QAction;
class QComboBox;
class QLabel;

namespace arbib {

class ArenaView;
class RobotPanel;
class SimulationRunner;

/// The first workbench window: the arena in the centre, driven live by a spiking network;
/// toolbar Start/Pause, Step, Reset, a speed control and a world chooser; a status bar with the
/// step, the simulated time and the collisions; the "Robot" dock with the sensor values and
/// wheel speeds. Opening a bad file shows the error and leaves the run as it was.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(const World& world, const Network& network, QWidget* parent = nullptr);
    ~MainWindow() override;

    SimulationRunner& runner() { return *runner_; }
    ArenaView& arenaView() { return *arena_; }
    RobotPanel& robotPanel() { return *panel_; }

    /// Loads a network file (Hi-NOON JSON) and runs it; shows a message box and returns false
    /// when the file cannot be read.
    bool openNetwork(const QString& path);
    /// Loads a built-in world by name or a world file (.json or Michel .world) and resets;
    /// shows a message box and returns false on bad input.
    bool openWorld(const QString& nameOrPath);
    /// What the network was loaded from, shown in the title ("figure2.json").
    void setNetworkSourceName(const QString& name);

public slots:
    void setRunning(bool running);
    void stepOnce();
    void reset();

private slots:
    void chooseNetworkFile();
    void chooseWorldFile();
    void worldChosen(int index);
    void speedChosen(int index);
    void showSnapshot(const arbib::ArenaSnapshot& snapshot);
    void runningChanged(bool running);
    void showWorld(const arbib::World& world);
    void about();

private:
    void createActions();
    void createToolBar();
    void createDock();
    void createStatusBar();
    void updateTitle();
    void selectWorldInChooser(const QString& label, const QString& nameOrPath);

    SimulationRunner* runner_ = nullptr;
    ArenaView* arena_ = nullptr;
    RobotPanel* panel_ = nullptr;

    QAction* runAction_ = nullptr;
    QAction* stepAction_ = nullptr;
    QAction* resetAction_ = nullptr;
    QAction* openNetworkAction_ = nullptr;
    QAction* openWorldAction_ = nullptr;
    QAction* fitAction_ = nullptr;
    QAction* labelsAction_ = nullptr;
    QAction* trailAction_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QComboBox* worldBox_ = nullptr;

    QLabel* stateLabel_ = nullptr;
    QLabel* stepLabel_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QLabel* collisionLabel_ = nullptr;

    QString networkName_;
    QString worldName_;
};

}  // namespace arbib
