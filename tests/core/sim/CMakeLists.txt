arbib_add_test(tst_behaviour tst_behaviour.cpp arbib-core)
