# launcher/process/: processes of this host: starting and watching a child
# (fork/exec, its end), the exit codes a launcher reads, and the address of
# the one network interface a run uses. No DDS, no simulation.
add_library(antsar_process child_process.cc network.cc)
target_include_directories(antsar_process PUBLIC ${PROJECT_SOURCE_DIR})
