// Reading a whole text file with a size cap, so a huge or endless input
// (a log, /dev/zero) is refused before it fills memory.
#pragma once

#include <cstddef>
#include <string>

namespace antsar {

struct TextFile {
  std::string text;
  std::string error;  // empty on success, else "PATH: reason" (one line)
};

// The file's bytes if it opens and holds at most max_bytes; otherwise an
// error naming the path and, for a file too large, the limit.
TextFile read_text_file(const std::string& path, size_t max_bytes);

}  // namespace antsar
