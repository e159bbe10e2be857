// Writing a sweep output whole or not at all (world/text_file.h's
// write_text_file): a reader, or a resumed sweep, never sees a half-written
// runs.csv, summary, chart or report.
#pragma once

#include <filesystem>
#include <string>

namespace antsar::sweep {

// Throws SweepError naming the file if it cannot be written.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace antsar::sweep
