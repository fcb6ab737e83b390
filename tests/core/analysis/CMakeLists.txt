# tests for core/analysis
arbib_add_test(tst_reproduction tst_reproduction.cpp arbib-core)
arbib_add_test(tst_mannwhitney tst_mannwhitney.cpp arbib-core)
arbib_add_test(tst_baldwinexperiment tst_baldwinexperiment.cpp arbib-core)
