add_library(antsar_world
  cell.cc
  grid.cc
  generator.cc
  presets.cc
  complexity.cc
  maze_io.cc
  radio.cc
  link_table.cc
  text_file.cc)
target_include_directories(antsar_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_world PUBLIC Eigen3::Eigen)

add_executable(antsar_calibrate tools/calibrate_presets.cc)
target_link_libraries(antsar_calibrate PRIVATE antsar_world)
