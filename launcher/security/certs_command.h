// antsar certs DIR: the CA, identities and signed documents of a secured
// run (see launcher/security/policy.h for what each identity may do).
#pragma once

#include <CLI/CLI.hpp>

namespace antsar::security {

void add_certs_command(CLI::App& app, int* exit_code);

}  // namespace antsar::security
