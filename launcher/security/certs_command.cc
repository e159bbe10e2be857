#include "launcher/security/certs_command.h"

#include <cstdio>
#include <ctime>
#include <memory>

#include "launcher/security/pki.h"
#include "launcher/security/policy.h"

namespace antsar::security {

void add_certs_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "certs", "Make a CA, identities and signed governance/permissions for antsar run --secure DIR");
  struct Settings {
    std::string dir;
    CertsOptions o;
    bool quiet = false;
  };
  auto s = std::make_shared<Settings>();
  cmd->add_option("dir", s->dir, "folder to write (created; files in it are replaced)")->required();
  cmd->add_option("--agents", s->o.agents, "agents of the runs these identities serve")
      ->check(CLI::Range(1, 65000))->capture_default_str();
  cmd->add_option("--agents-per-process", s->o.per_process, "agents per agent process (one identity each)")
      ->check(CLI::Range(1, 65000))->capture_default_str();
  cmd->add_option("--days", s->o.days, "validity of every certificate and permission, days")
      ->check(CLI::Range(1, 36500))->capture_default_str();
  cmd->add_flag("--shared-agent", s->o.shared_agent,
                "one identity for every agent process (any agent may then write any agent's partition)");
  cmd->add_flag("--quiet,-q", s->quiet, "print nothing");
  cmd->callback([s, exit_code] {
    const auto names = write_certs(s->dir, s->o, static_cast<int64_t>(std::time(nullptr)));
    if (!s->quiet)
      std::printf("antsar certs: %zu identities (world, relay, %zu agent) in %s, valid %d days; CA key: %s/ca.key.pem\n",
                  names.size(), names.size() - 2, s->dir.c_str(), s->o.days, s->dir.c_str());
    *exit_code = 0;
  });
}

}  // namespace antsar::security
