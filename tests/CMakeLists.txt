# One GoogleTest binary per library: tests/<lib>/*_test.cc -> <lib>_tests.
find_package(GTest REQUIRED)
include(GoogleTest)

function(antsar_test_suite name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cc)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name}_tests ${srcs})
  target_link_libraries(${name}_tests PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(${name}_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name}_tests PRIVATE
    ANTSAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ANTSAR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

antsar_test_suite(world antsar_world)
antsar_test_suite(agent antsar_agent)
antsar_test_suite(relay antsar_relay)
antsar_test_suite(sim antsar_sim)
antsar_test_suite(process antsar_process)
antsar_test_suite(security antsar_security)
antsar_test_suite(sweep antsar_sweep)
if(ANTSAR_DDS)
  antsar_test_suite(dds antsar_dds)
  # The wrapper's tests have a topic type of their own (tests/dds/test_types.idl).
  idlc_generate(TARGET antsar_test_types FILES dds/test_types.idl WARNINGS no-implicit-extensibility)
  target_link_libraries(dds_tests PRIVATE antsar_test_types)
  target_include_directories(dds_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  # The programs end to end: antsar run and its processes (tests/apps),
  # with a stranger on a run's domain for the security and hostile tests
  # (tests/rogue).
  add_executable(antsar_rogue rogue/rogue.cc)
  target_link_libraries(antsar_rogue PRIVATE antsar_nodes)
  antsar_test_suite(apps antsar_nodes antsar_sim)
  add_dependencies(apps_tests antsar antsar-world antsar-agent antsar-relay antsar_rogue)
endif()

# docker/: the compose file, the Kubernetes manifest and the Slurm script
# name only roles and flags this build's antsar run accepts (no Docker
# engine or cluster here: tests/docker/check_docker_files.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND TARGET antsar)
  add_test(NAME DockerFiles.NameOnlyRolesAndFlagsAntsarRunAccepts
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/docker/check_docker_files.py
            ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin)
  set_tests_properties(DockerFiles.NameOnlyRolesAndFlagsAntsarRunAccepts PROPERTIES TIMEOUT 120)
endif()

# Every DDS domain id in the tests belongs to one test (ctest -j runs them
# side by side); the fixture's clash shows the check can fail.
if(Python3_FOUND)
  add_test(NAME Domains.EveryTestHasItsOwnDomain
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/lint/domains_check.py ${PROJECT_SOURCE_DIR}/tests)
  add_test(NAME Domains.TheCheckFindsTwoTestsOnOneDomain
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/lint/domains_check.py
            ${PROJECT_SOURCE_DIR}/tests/lint/fixtures/clash)
  set_tests_properties(Domains.TheCheckFindsTwoTestsOnOneDomain PROPERTIES
    PASS_REGULAR_EXPRESSION "domain 108 is used by 2 tests: two_tests.cc:First[.]UsesOneHundredAndEight [(]line 3[)], two_tests.cc:Second[.]UsesItToo [(]line 6[)]\ndomain 109 is used by 2 tests: two_tests.cc:Second[.]UsesItToo [(]line 7[)], two_tests.cc:Third[.]UsesItOnlyHere [(]line 10[)]\n2 domains, 2 shared")
endif()

if(ANTSAR_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(antsar_bench bench/engine_bench.cc)
  target_link_libraries(antsar_bench PRIVATE antsar_sim benchmark::benchmark)
  target_include_directories(antsar_bench PRIVATE ${PROJECT_SOURCE_DIR})
  add_executable(antsar_sharing_bound bench/sharing_bound.cc)
  target_link_libraries(antsar_sharing_bound PRIVATE antsar_sim CLI11::CLI11)
  target_include_directories(antsar_sharing_bound PRIVATE ${PROJECT_SOURCE_DIR})
  # A second, minimal implementation of the exchange must send the engine's
  # messages and bytes and end with the engine's maps on the engine's own
  # trajectories (it exits 1 if not), with its AVX2 kernels (where the CPU
  # has them) and its plain loops.
  add_test(NAME SharingBound.MinimalSharingSendsTheEnginesMessagesAndBytes COMMAND antsar_sharing_bound --rounds 1)
  add_test(NAME SharingBound.PortableLoopsSendTheEnginesMessagesAndBytes
    COMMAND antsar_sharing_bound --rounds 1 --portable)
  set_tests_properties(SharingBound.MinimalSharingSendsTheEnginesMessagesAndBytes
    SharingBound.PortableLoopsSendTheEnginesMessagesAndBytes PROPERTIES TIMEOUT 300)
endif()

# Fuzzing (tests/fuzz): the libFuzzer targets need clang, so they are built
# by a second, instrumented build of this project in build/fuzz; each runs
# for a fixed budget from its seed corpus as one test. Skipped, with a
# message, where clang or its fuzzer runtime is missing (scripts/setup
# installs both).
set(ANTSAR_FUZZ_SECONDS 8 CACHE STRING "Seconds each fuzz target runs in the test suite")
find_program(ANTSAR_CLANGXX NAMES clang++)
find_program(ANTSAR_CLANG NAMES clang)
set(antsar_fuzz_ok FALSE)
if(ANTSAR_CLANGXX AND ANTSAR_CLANG AND ANTSAR_DDS)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cc
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${ANTSAR_CLANGXX} -fsanitize=fuzzer,address ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cc
                          -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                  RESULT_VARIABLE antsar_fuzz_probe OUTPUT_QUIET ERROR_QUIET)
  if(antsar_fuzz_probe EQUAL 0)
    set(antsar_fuzz_ok TRUE)
  endif()
endif()
if(antsar_fuzz_ok)
  include(ExternalProject)
  ExternalProject_Add(antsar_fuzz
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${PROJECT_BINARY_DIR}/fuzz
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${ANTSAR_CLANGXX} -DCMAKE_C_COMPILER=${ANTSAR_CLANG}
               -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANTSAR_FUZZ=ON
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --target fuzz_all
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)
  foreach(name maze scenario experiment samples checkpoint)
    set(dict ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}.dict)
    if(NOT EXISTS ${dict})
      set(dict "")
    endif()
    add_test(NAME Fuzz.${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${PROJECT_BINARY_DIR}/fuzz/bin/fuzz_${name}
              ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name} ${ANTSAR_FUZZ_SECONDS} ${dict})
    set_tests_properties(Fuzz.${name} PROPERTIES TIMEOUT 120)
  endforeach()
else()
  message(STATUS "antsar: clang with libFuzzer not found: the fuzz targets (tests/fuzz) are not built")
endif()
