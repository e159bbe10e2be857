add_library(antsar_relay
  agent_graph.cc
  dijkstra.cc
  depth.cc
  relay_rules.cc
  chain_builder.cc)
target_include_directories(antsar_relay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_relay PUBLIC antsar_world)
