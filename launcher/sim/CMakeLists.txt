# launcher/sim/: the simulation core over world/, agent/ and relay/: the
# scenario and its fault schedule, the world state, the radio medium, the
# mission (Phase I/II logic and route repair), the team, the in-process
# engine, the recorder of a run's result (both engines') and the result
# itself (JSON and SVG). No DDS, no processes.
add_library(antsar_sim
  scenario.cc
  scenario_options.cc
  fault_schedule.cc
  radio_cuts.cc
  world_state.cc
  medium.cc
  in_process_radio.cc
  mission.cc
  mission_checkpoint.cc
  team.cc
  engine.cc
  recorder.cc
  result.cc
  svg.cc)
target_include_directories(antsar_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_sim PUBLIC antsar_world antsar_agent antsar_relay
  CLI11::CLI11 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(OpenMP_CXX_FOUND)
  target_link_libraries(antsar_sim PRIVATE OpenMP::OpenMP_CXX)
endif()
