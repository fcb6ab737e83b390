# widget tests (run offscreen, see tests/CMakeLists.txt)
arbib_add_test(tst_arenaview tst_arenaview.cpp arbib-widgets)
arbib_add_test(tst_mainwindow tst_mainwindow.cpp arbib-widgets)
