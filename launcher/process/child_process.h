// Starting helper processes that never outlive their parent: the emulation's
// world, relay and agents under `antsar run`, and `antsar run` itself under
// `antsar sweep --engine dds`.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace antsar {

// The folder of the running executable (its siblings are the other binaries).
std::string self_dir();

// Starts args[0] with args, stdout and stderr appended to `log` (or kept if
// empty). The child gets SIGTERM when this process dies (PDEATHSIG survives
// exec). With own_group it runs in a process group of its own, so a
// terminal's ^C reaches only this process, which decides what to do.
pid_t spawn(const std::vector<std::string>& args, const std::string& log, bool own_group = false);

}  // namespace antsar
