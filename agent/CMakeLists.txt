add_library(antsar_agent
  model.cc
  map_memory.cc
  pheromone_map.cc
  home_path.cc
  home_field.cc
  relay_point.cc
  controller.cc)
target_include_directories(antsar_agent PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_agent PUBLIC antsar_world)
