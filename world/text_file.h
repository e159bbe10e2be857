// Reading a whole text file with a size cap, so a huge or endless input
// (a log, /dev/zero) is refused before it fills memory; writing one whole
// or not at all, so a reader never sees half of a result.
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

// Who may read a written file: anyone the umask allows, or only its owner
// (a private key: 0600 from its creation, never readable for a moment).
enum class FileAccess { Default, OwnerOnly };

// Writes text to path whole: into PATH.tmp.PID beside it, then renamed over
// it, so a reader sees the old file or the new one, never a part. A path
// that exists and is not a regular file (/dev/stdout, a pipe, a symlink)
// is written in place. Throws std::runtime_error "PATH: cannot write
// (reason)" and leaves no temporary file behind.
void write_text_file(const std::string& path, const std::string& text, FileAccess access = FileAccess::Default);

}  // namespace antsar
