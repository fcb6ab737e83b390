# tests for core/khepera
arbib_add_test(tst_protocol tst_protocol.cpp arbib-core)
arbib_add_test(tst_epuckprotocol tst_epuckprotocol.cpp arbib-core)
arbib_add_test(tst_robotmapping tst_robotmapping.cpp arbib-core)
arbib_add_test(tst_robotlinkspec tst_robotlinkspec.cpp arbib-core)
arbib_add_test(tst_calibrationfit tst_calibrationfit.cpp arbib-core)
arbib_add_test(tst_seriallink tst_seriallink.cpp arbib-core)
# End to end through the `arbib` executable (emulate + run as processes).
arbib_add_test(tst_serialcli tst_serialcli.cpp arbib-core)
target_compile_definitions(tst_serialcli PRIVATE ARBIB_CLI="$<TARGET_FILE:arbib>"
                           ARBIB_WORKBENCH="$<TARGET_FILE:arbib-workbench>")
add_dependencies(tst_serialcli arbib arbib-workbench)
# `arbib calibrate` against `arbib emulate` with mis-scaled sensors, as processes.
arbib_add_test(tst_calibratecli tst_calibratecli.cpp arbib-core)
target_compile_definitions(tst_calibratecli PRIVATE ARBIB_CLI="$<TARGET_FILE:arbib>")
add_dependencies(tst_calibratecli arbib)
# The e-puck link against `arbib emulate --robot epuck` as a process, and `arbib run` on it.
arbib_add_test(tst_epucklink tst_epucklink.cpp arbib-core)
target_compile_definitions(tst_epucklink PRIVATE ARBIB_CLI="$<TARGET_FILE:arbib>")
add_dependencies(tst_epucklink arbib)
