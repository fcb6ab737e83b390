arbib_add_test(tst_irsensor tst_irsensor.cpp arbib-core)
arbib_add_test(tst_lightsensor tst_lightsensor.cpp arbib-core)
arbib_add_test(tst_motion tst_motion.cpp arbib-core)
set_tests_properties(tst_irsensor tst_lightsensor tst_motion PROPERTIES LABELS robot)
