# The in-process engine (shared with the DDS emulation) and the CLI.
add_library(antsar_engine
  scenario.cc
  fault_schedule.cc
  radio_cuts.cc
  scenario_options.cc
  result.cc
  world_state.cc
  medium.cc
  mission.cc
  team.cc
  engine.cc
  svg.cc
  network.cc
  child_process.cc
  run_command.cc)
target_include_directories(antsar_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_engine PUBLIC antsar_world antsar_agent antsar_relay antsar_security
  CLI11::CLI11 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(OpenMP_CXX_FOUND)
  target_link_libraries(antsar_engine PRIVATE OpenMP::OpenMP_CXX)
endif()

option(ANTSAR_SWEEP "Build antsar sweep" ON)
if(ANTSAR_SWEEP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/CMakeLists.txt)
  add_subdirectory(sweep)
endif()

add_subdirectory(security)

add_executable(antsar antsar.cc)
target_link_libraries(antsar PRIVATE antsar_engine antsar_security)
if(TARGET antsar_sweep)
  target_link_libraries(antsar PRIVATE antsar_sweep)
  target_compile_definitions(antsar PRIVATE ANTSAR_HAVE_SWEEP=1)
endif()
