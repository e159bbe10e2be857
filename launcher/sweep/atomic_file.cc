#include "launcher/sweep/atomic_file.h"

#include <stdexcept>

#include "launcher/sweep/experiment.h"
#include "world/text_file.h"

namespace antsar::sweep {

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  try {
    write_text_file(path.string(), text);
  } catch (const std::runtime_error& e) {
    throw SweepError(e.what());
  }
}

}  // namespace antsar::sweep
