# DDS Security's files for antsar (issue 14): CA, identities and signed
# documents over OpenSSL's libcrypto (pki), the run's policy (policy), and
# the `antsar certs` subcommand. No DDS here: the processes pass the files
# to Cyclone through idl/config.
find_package(OpenSSL REQUIRED)
add_library(antsar_security pki.cc policy.cc certs_command.cc)
target_include_directories(antsar_security PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_security PUBLIC CLI11::CLI11 PRIVATE OpenSSL::Crypto)
