arbib_add_test(tst_behaviour tst_behaviour.cpp arbib-core)
arbib_add_test(tst_simulation tst_simulation.cpp arbib-core)
arbib_add_test(tst_examples tst_examples.cpp arbib-core)
