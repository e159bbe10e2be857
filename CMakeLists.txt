cmake_minimum_required(VERSION 3.20)
project(antsar VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every executable lands in build/bin, so antsar run finds its siblings.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(ANTSAR_DDS "Build the Cyclone DDS emulation" ON)
option(ANTSAR_TESTS "Build the tests" ON)
option(ANTSAR_BENCH "Build the benchmarks" ON)
# The fuzzing build (clang only; the normal build makes one in build/fuzz):
# every library instrumented for libFuzzer, with AddressSanitizer and UBSan.
option(ANTSAR_FUZZ "Build the libFuzzer targets (tests/fuzz) instead of the tests" OFF)
if(ANTSAR_FUZZ)
  set(ANTSAR_TESTS OFF)
  set(ANTSAR_BENCH OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP)

add_compile_options(-Wall -Wextra)

# The science: world (maze, beacon, radio), agent (decision logic), relay
# (chain building). Above them the house, launcher/ (see its CMakeLists).
add_subdirectory(world)
add_subdirectory(agent)
add_subdirectory(relay)
if(ANTSAR_DDS)
  find_package(CycloneDDS REQUIRED)
  add_subdirectory(idl)
endif()
add_subdirectory(launcher)

if(ANTSAR_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ANTSAR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
