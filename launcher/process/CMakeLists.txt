# launcher/process/: processes of this host: starting, watching and ending
# children (fork/exec, their ends, their logs), the DDS domain a run holds
# on this host, the exit codes a launcher reads, and the address of the one
# network interface a run uses. No DDS, no simulation.
add_library(antsar_process child_process.cc domain_claim.cc network.cc)
target_include_directories(antsar_process PUBLIC ${PROJECT_SOURCE_DIR})
