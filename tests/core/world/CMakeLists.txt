arbib_add_test(tst_worldjson tst_worldjson.cpp arbib-core)
arbib_add_test(tst_michelworld tst_michelworld.cpp arbib-core)
set_tests_properties(tst_worldjson tst_michelworld PROPERTIES LABELS world)
