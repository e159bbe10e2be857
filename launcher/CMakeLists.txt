# launcher/: the house above the three science libraries (world/, agent/,
# relay/), one folder and one library per layer, each depending only on the
# ones listed before it:
#
#   sim/       antsar_sim       the simulation core and the in-process engine
#   process/   antsar_process   child processes, exit codes, the interface
#   sweep/     antsar_sweep     experiments: plans, runner, CSV, charts, report
#   dds/       antsar_dds       the Cyclone wrapper and the wire protocol
#   security/  antsar_security  DDS Security's files (no DDS: partition names only)
#   nodes/     antsar_nodes     the emulation's processes as classes
#   apps/      antsar_apps      the antsar CLI, antsar run, the process mains
add_subdirectory(sim)
add_subdirectory(process)
add_subdirectory(sweep)
if(ANTSAR_DDS)
  add_subdirectory(dds)
endif()
add_subdirectory(security)
if(ANTSAR_DDS)
  add_subdirectory(nodes)
endif()
add_subdirectory(apps)
