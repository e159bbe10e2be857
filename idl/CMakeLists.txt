# idl/: the Cyclone DDS layer of antsar.
#
#   antsar_idl   idlc output of antsar.idl (antsar.h / antsar.c), compiled
#                into antsar_dds only (never link it elsewhere: its .c would
#                be compiled twice).
#   antsar_dds   static library: the RAII wrapper over the Cyclone C API
#                (namespace antsar::dds), the generated topic types and the
#                embedded project configuration idl/cyclonedds.xml.
#   antsar_dds_probe  discovery-time probe (idl/tools/probe.cc).
#
# Include rule: no file outside idl/ includes <dds/dds.h> directly. The
# wrapper headers ("idl/dds.h", "idl/topics.h") and the generated header
# ("idl/antsar.h", which itself includes the Cyclone headers) are the only
# way in, and the generated types are used only inside idl/ and in the
# DDS-facing process code (the world-server, agent, relay and launcher
# main programs), never in the world/, agent/ or relay/ libraries, which
# must stay buildable with ANTSAR_DDS=OFF.

find_package(CycloneDDS REQUIRED)

# Generated into <build>/idl/ so that both "idl/antsar.h" (via the project
# binary dir) and "antsar.h" (what antsar.c itself includes) resolve.
idlc_generate(TARGET antsar_idl
  FILES antsar.idl
  WARNINGS no-implicit-extensibility)

# Embed the configuration at build time as a raw string literal.
set(ANTSAR_DDS_XML_FILE ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds.xml)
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
  ${CMAKE_CURRENT_BINARY_DIR}/config_xml.cc)
target_link_libraries(antsar_dds PRIVATE antsar_idl)
target_link_libraries(antsar_dds PUBLIC CycloneDDS::ddsc)
# "idl/dds.h" from the source tree, "idl/antsar.h" from the build tree.
get_filename_component(ANTSAR_DDS_SRC_ROOT ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
get_filename_component(ANTSAR_DDS_BIN_ROOT ${CMAKE_CURRENT_BINARY_DIR} DIRECTORY)
target_include_directories(antsar_dds PUBLIC
  ${ANTSAR_DDS_SRC_ROOT}
  ${ANTSAR_DDS_BIN_ROOT})
target_compile_features(antsar_dds PUBLIC cxx_std_20)
# Ensure the generated header exists before anything that links antsar_dds
# is compiled.
add_dependencies(antsar_dds antsar_idl_generate)
set_target_properties(antsar_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(antsar_dds_probe tools/probe.cc)
target_link_libraries(antsar_dds_probe PRIVATE antsar_dds)
