#include "world/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace antsar {

TextFile read_text_file(const std::string& path, size_t max_bytes) {
  TextFile f;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    f.error = path + ": cannot open file";
    return f;
  }
  // Read in chunks, never more than one past the cap: a device that never
  // ends stops there.
  char chunk[1 << 16];
  while (in && f.text.size() <= max_bytes) {
    in.read(chunk, static_cast<std::streamsize>(std::min(sizeof chunk, max_bytes + 1 - f.text.size())));
    f.text.append(chunk, static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) {
    f.error = path + ": read error";
  } else if (f.text.size() > max_bytes) {
    f.error = path + ": larger than " + std::to_string(max_bytes) + " bytes, the limit for this file";
  }
  if (!f.error.empty()) f.text.clear();
  return f;
}

namespace {

// Writes text to path (created with mode if new, else truncated); false
// with errno's reason.
bool write_all(const std::string& path, const std::string& text, int flags, mode_t mode, std::string* reason) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | flags, mode);
  bool ok = fd >= 0;
  for (size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<size_t>(n);
  }
  if (!ok) *reason = std::strerror(errno != 0 ? errno : EIO);
  if (fd >= 0 && ::close(fd) != 0 && ok) {
    ok = false;
    *reason = std::strerror(errno);
  }
  return ok;
}

}  // namespace

void write_text_file(const std::string& path, const std::string& text, FileAccess access) {
  namespace fs = std::filesystem;
  const mode_t mode = access == FileAccess::OwnerOnly ? 0600 : 0666;  // less the umask
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  std::string reason;
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (!write_all(path, text, O_TRUNC, mode, &reason)) throw std::runtime_error(path + ": cannot write (" + reason + ")");
    return;
  }
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  fs::remove(tmp, ec);  // a killed earlier writer's, so O_EXCL creates it with mode
  if (!write_all(tmp, text, O_EXCL, mode, &reason)) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write (" + reason + ")");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace antsar
