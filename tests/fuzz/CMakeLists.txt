# libFuzzer targets, built only in the fuzzing build (ANTSAR_FUZZ=ON with
# clang: every library instrumented, AddressSanitizer and UBSan on). The
# normal build makes that build in build/fuzz and runs each target for a
# few seconds as a test (tests/CMakeLists.txt, tests/fuzz/run_fuzz.sh).
set(antsar_fuzz_targets
  maze antsar_world
  scenario antsar_sim
  experiment antsar_sweep
  samples antsar_dds
  checkpoint antsar_sim)
set(all)
while(antsar_fuzz_targets)
  list(POP_FRONT antsar_fuzz_targets name lib)
  add_executable(fuzz_${name} fuzz_${name}.cc)
  target_link_libraries(fuzz_${name} PRIVATE ${lib})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND all fuzz_${name})
endwhile()
add_custom_target(fuzz_all DEPENDS ${all})
