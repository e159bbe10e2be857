# launcher/nodes/: the emulation's processes as classes over antsar_dds and
# the simulation core: what every process shares (options, participant,
# parent watch, faults it acts on itself), and the world-server, the agent
# process and the relay (world_server.h, agent_node.h, relay_node.h).
add_library(antsar_nodes process.cc world_server.cc agent_node.cc relay_node.cc)
target_include_directories(antsar_nodes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_nodes PUBLIC antsar_dds antsar_security antsar_process spdlog::spdlog)
