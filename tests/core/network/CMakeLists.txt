# tests for core/network
arbib_add_test(tst_neuronmodel tst_neuronmodel.cpp arbib-core)
arbib_add_test(tst_compilednetwork tst_compilednetwork.cpp arbib-core)
arbib_add_test(tst_motordecoder tst_motordecoder.cpp arbib-core)
arbib_add_test(tst_networkjson tst_networkjson.cpp arbib-core)
arbib_add_test(tst_brian2check tst_brian2check.cpp arbib-core)
arbib_add_test(tst_plasticity tst_plasticity.cpp arbib-core)
arbib_add_test(tst_learningprotocols tst_learningprotocols.cpp arbib-core)
arbib_add_test(tst_pruning tst_pruning.cpp arbib-core)
