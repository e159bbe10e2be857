# launcher/security/: DDS Security's files for antsar: CA, identities and
# signed documents over OpenSSL's libcrypto (pki), the run's policy
# (policy: which identity writes in which partition, launcher/dds/partitions.h,
# a header of names only), and the `antsar certs` subcommand. No DDS here:
# the processes pass the files to Cyclone (launcher/nodes/process.cc).
find_package(OpenSSL REQUIRED)
add_library(antsar_security pki.cc policy.cc certs_command.cc)
target_include_directories(antsar_security PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_security PUBLIC antsar_process CLI11::CLI11 PRIVATE antsar_world OpenSSL::Crypto)
