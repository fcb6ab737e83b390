# arbib-widgets: Qt Widgets views and editors on top of arbib-core.
qt_add_library(arbib-widgets STATIC)
target_include_directories(arbib-widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arbib-widgets PUBLIC arbib-core Qt6::Widgets Qt6::PrintSupport
                      QCustomPlotQt6::QCustomPlotQt6 PRIVATE arbib-warnings)
target_compile_definitions(arbib-widgets PUBLIC QCUSTOMPLOT_USE_LIBRARY)
set_target_properties(arbib-widgets PROPERTIES AUTOMOC ON)
target_sources(arbib-widgets PRIVATE
  arena/ArenaSnapshot.h
  arena/ArenaView.cpp arena/ArenaView.h
  common/ValueBar.cpp common/ValueBar.h
  mainwindow/MainWindow.cpp mainwindow/MainWindow.h
  robot/RobotPanel.cpp robot/RobotPanel.h
  sim/SimulationRunner.cpp sim/SimulationRunner.h
)
