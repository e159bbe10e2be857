# The DDS-facing half of the emulation: protocol helpers and fault decisions
# shared by antsar-world, antsar-agent and antsar-relay.
add_library(antsar_emulation protocol.cc faults.cc)
target_link_libraries(antsar_emulation PUBLIC antsar_engine antsar_dds antsar_security spdlog::spdlog)
target_include_directories(antsar_emulation PUBLIC ${PROJECT_SOURCE_DIR})
