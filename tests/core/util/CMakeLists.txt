arbib_add_test(tst_rng tst_rng.cpp arbib-core)
arbib_add_test(tst_atomicfile tst_atomicfile.cpp arbib-core)
