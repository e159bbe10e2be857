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
if(TARGET antsar_agent)
  antsar_test_suite(agent antsar_agent)
endif()
if(TARGET antsar_relay)
  antsar_test_suite(relay antsar_relay)
endif()
if(TARGET antsar_engine)
  antsar_test_suite(engine antsar_engine)
endif()
if(TARGET antsar_sweep)
  antsar_test_suite(sweep antsar_sweep)
endif()
if(TARGET antsar_security)
  antsar_test_suite(security antsar_security)
endif()
if(TARGET antsar_dds)
  antsar_test_suite(dds antsar_dds)
endif()
if(TARGET antsar-world)
  # A stranger on a run's domain, for the security tests (tests/rogue).
  add_executable(antsar_rogue rogue/rogue.cc)
  target_link_libraries(antsar_rogue PRIVATE antsar_emulation)
  antsar_test_suite(emulation antsar_emulation)
  add_dependencies(emulation_tests antsar antsar-world antsar-agent antsar-relay antsar_rogue)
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

if(ANTSAR_BENCH AND TARGET antsar_engine)
  find_package(benchmark REQUIRED)
  add_executable(antsar_bench bench/engine_bench.cc)
  target_link_libraries(antsar_bench PRIVATE antsar_engine benchmark::benchmark)
  target_include_directories(antsar_bench PRIVATE ${PROJECT_SOURCE_DIR})
endif()
