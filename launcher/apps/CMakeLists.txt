# launcher/apps/: the programs. antsar_apps holds the antsar CLI's own
# commands (antsar run: the launcher that starts, supervises and collects a
# multi-process run); the executables are thin mains over the libraries.
add_library(antsar_apps run_command.cc)
target_include_directories(antsar_apps PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_apps PUBLIC antsar_sim antsar_security antsar_process CLI11::CLI11)

add_executable(antsar antsar.cc)
target_link_libraries(antsar PRIVATE antsar_apps antsar_sweep)

if(ANTSAR_DDS)
  add_executable(antsar-world world_main.cc)
  target_link_libraries(antsar-world PRIVATE antsar_nodes)
  add_executable(antsar-agent agent_main.cc)
  target_link_libraries(antsar-agent PRIVATE antsar_nodes)
  add_executable(antsar-relay relay_main.cc)
  target_link_libraries(antsar-relay PRIVATE antsar_nodes)
endif()
