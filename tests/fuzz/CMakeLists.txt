# Fuzz targets for every reader of outside input. With ARBIB_FUZZ=ON (clang, the `fuzz` preset)
# they are libFuzzer binaries; otherwise each is built with a replay main and CTest feeds it its
# seed corpus, so the corpus is a regression test in every build.
function(arbib_add_fuzzer name corpus)
  if(ARBIB_FUZZ)
    add_executable(${name} ${name}.cpp FuzzSupport.h)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${name}.cpp FuzzSupport.h FuzzReplayMain.cpp)
    add_test(NAME ${name}_corpus COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  endif()
  target_link_libraries(${name} PRIVATE arbib-core arbib-warnings)
endfunction()

arbib_add_fuzzer(fuzz_network network)
arbib_add_fuzzer(fuzz_world world)
arbib_add_fuzzer(fuzz_michel michel)
arbib_add_fuzzer(fuzz_config config)
arbib_add_fuzzer(fuzz_protocol protocol)
