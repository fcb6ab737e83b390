# One Qt Test class per file; each file is its own executable and CTest test, run offscreen.
# arbib_add_test(NAME SOURCE LIBS...) where LIBS is arbib-core or arbib-widgets. Helpers shared by
# several tests are header-only, in support/.
function(arbib_add_test name source)
  qt_add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE Qt6::Test arbib-warnings ${ARGN})
  # Shared test helpers: #include "support/....h".
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE ARBIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  # Qt Test's watchdog would abort one test function after 300 s, before CTest's own limit: on a
  # machine loaded by other builds tst_brian2check's plastic-network function once took longer.
  # One limit, CTest's, applies to the whole test.
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=600000" TIMEOUT 600)
endfunction()

if(ARBIB_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(install)

# core's layer order (docs/architecture.md), checked on the sources.
add_test(NAME architecture_layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)
