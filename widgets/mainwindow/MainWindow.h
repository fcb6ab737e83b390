#pragma once
#include <QMainWindow>
#include <QStringList>
#include <QTimer>

#include "arena/ArenaSnapshot.h"
#include "network/Network.h"
#include "sim/ActivityFrame.h"
#include "world/World.h"

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QUndoGroup;

namespace arbib {

class ArenaView;
class EvolutionPanel;
class LivePlots;
class NetworkDocument;
class NetworkEditor;
class RobotPanel;
class SimulationRunner;
class WorldDocument;
class WorldEditor;

/// The workbench window, in the spirit of Michel's Khepera Simulator: the arena (and world
/// editor) in the centre; docks for the network diagram editor, the live plots, evolution and
/// the robot's instruments. Toolbar Start/Pause, Step, Reset, a speed control, the world
/// chooser and the sensor display toggle (distance / light / none); status bar with the step,
/// time and collisions. The network document drives the robot at once after every edit; a
/// running evolution can drive it with each generation's best instead. Layout, recent files
/// and preferences live in QSettings (restoreSettings()/saveSettings()).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(const World& world, const Network& network, QWidget* parent = nullptr);
    ~MainWindow() override;

    SimulationRunner& runner() { return *runner_; }
    ArenaView& arenaView() { return *arena_; }
    RobotPanel& robotPanel() { return *panel_; }
    NetworkDocument& networkDocument() { return *netDoc_; }
    NetworkEditor& networkEditor() { return *netEditor_; }
    WorldDocument& worldDocument() { return *worldDoc_; }
    WorldEditor& worldEditor() { return *worldEditor_; }
    LivePlots& livePlots() { return *plots_; }
    EvolutionPanel& evolutionPanel() { return *evolution_; }

    /// Loads a network file into the editor and runs it; shows a message box and returns false
    /// when the file cannot be read.
    bool openNetwork(const QString& path);
    /// Loads a built-in world by name or a world file (.json or Michel .world) and resets;
    /// shows a message box and returns false on bad input.
    bool openWorld(const QString& nameOrPath);
    /// What the network was loaded from, shown in the title ("figure2.json").
    void setNetworkSourceName(const QString& name);

    /// Window layout, recent files and preferences from QSettings; saveSettings() runs on
    /// close once restoreSettings() was called (tests leave both alone).
    void restoreSettings();
    void saveSettings() const;

public slots:
    void setRunning(bool running);
    void stepOnce();
    void reset();
    /// Distance -> light -> none -> distance (Michel's sensor display toggle).
    void cycleSensorDisplay();

protected:
    void closeEvent(QCloseEvent* event) override;

private slots:
    void chooseNetworkFile();
    void chooseWorldFile();
    void worldChosen(int index);
    void speedChosen(int index);
    void showSnapshot(const arbib::ArenaSnapshot& snapshot);
    void showActivity(const arbib::ActivityFrame& frame);
    void runningChanged(bool running);
    void showWorld(const arbib::World& world);
    void about();

private:
    void createActions();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void createLanguageMenu(QMenu* view);
    void updateTitle();
    void selectWorldInChooser(const QString& label, const QString& nameOrPath);
    void documentNetworkChanged();
    void watchEvolutionBest(const arbib::Network& best, const QString& label);
    void applyPendingBest();
    void loadIntoEditor(const arbib::Network& net, const QString& path);
    void newWorld();
    bool saveWorld();
    bool saveWorldAs();
    void addRecent(const QString& key, const QString& path);
    void rebuildRecentMenu();
    void updateSensorDisplayAction();

    SimulationRunner* runner_ = nullptr;
    ArenaView* arena_ = nullptr;
    RobotPanel* panel_ = nullptr;
    NetworkDocument* netDoc_ = nullptr;
    NetworkEditor* netEditor_ = nullptr;
    WorldDocument* worldDoc_ = nullptr;
    WorldEditor* worldEditor_ = nullptr;
    LivePlots* plots_ = nullptr;
    EvolutionPanel* evolution_ = nullptr;
    QUndoGroup* undoGroup_ = nullptr;

    QAction* runAction_ = nullptr;
    QAction* stepAction_ = nullptr;
    QAction* resetAction_ = nullptr;
    QAction* openNetworkAction_ = nullptr;
    QAction* openWorldAction_ = nullptr;
    QAction* fitAction_ = nullptr;
    QAction* sensorDisplayAction_ = nullptr;
    QAction* trailAction_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QComboBox* worldBox_ = nullptr;

    QLabel* stateLabel_ = nullptr;
    QLabel* stepLabel_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QLabel* collisionLabel_ = nullptr;
    QLabel* sourceLabel_ = nullptr;

    QString networkName_;
    QString worldName_;
    QStringList recentNetworks_;
    QStringList recentWorlds_;
    bool settingsRestored_ = false;
    Network pendingBest_;
    QString pendingBestLabel_;
    QTimer watchTimer_;
};

}  // namespace arbib
