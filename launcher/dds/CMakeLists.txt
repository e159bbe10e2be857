# launcher/dds/: the Cyclone DDS layer. antsar_dds is the thin RAII wrapper
# over Cyclone's C API (namespace antsar::dds: participant, topics, QoS,
# readers and writers, the project's configuration), the wire protocol of a
# run (partitions, sample checks, Orders and reports; encode and decode side
# by side) and the seeded fault decisions on pheromone traffic.
#
# Include rule: no file outside launcher/dds/ includes <dds/dds.h>; the
# wrapper headers and the generated "idl/antsar.h" are the only way in.
#
#   antsar_dds_probe  discovery-time probe (tools/probe.cc)

# The configuration, embedded at build time as a raw string literal.
set(ANTSAR_DDS_XML_FILE ${PROJECT_SOURCE_DIR}/idl/cyclonedds.xml)
file(READ ${ANTSAR_DDS_XML_FILE} ANTSAR_DDS_XML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ANTSAR_DDS_XML_FILE})
configure_file(config_xml.cc.in ${CMAKE_CURRENT_BINARY_DIR}/config_xml.cc @ONLY)

add_library(antsar_dds STATIC
  bind.cc
  error.cc
  entity.cc
  qos.cc
  config.cc
  participant.cc
  waitset.cc
  endpoint.cc
  topics.cc
  protocol.cc
  faults.cc
  copies.cc
  resend.cc
  ${CMAKE_CURRENT_BINARY_DIR}/config_xml.cc)
target_link_libraries(antsar_dds PRIVATE antsar_idl)
target_link_libraries(antsar_dds PUBLIC antsar_sim CycloneDDS::ddsc)
# "launcher/dds/dds.h" from the source tree, "idl/antsar.h" from the build tree.
target_include_directories(antsar_dds PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# The generated header exists before anything that links antsar_dds is
# compiled.
add_dependencies(antsar_dds antsar_idl_generate)
set_target_properties(antsar_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(antsar_dds_probe tools/probe.cc)
target_link_libraries(antsar_dds_probe PRIVATE antsar_dds)
