#include "world/text_file.h"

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

// Writes text to path as it is (truncating it); false with errno's reason.
bool write_in_place(const std::string& path, const std::string& text, std::string* reason) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (out) out.flush();
  if (out) return true;
  *reason = errno != 0 ? std::strerror(errno) : "write failed";
  return false;
}

}  // namespace

void write_text_file(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  std::string reason;
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (!write_in_place(path, text, &reason)) throw std::runtime_error(path + ": cannot write (" + reason + ")");
    return;
  }
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  if (!write_in_place(tmp, text, &reason)) {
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
