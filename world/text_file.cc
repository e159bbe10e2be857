#include "world/text_file.h"

#include <algorithm>
#include <fstream>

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

}  // namespace antsar
