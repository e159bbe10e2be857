#include "launcher/sweep/csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace antsar::sweep {

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_line(const CsvRow& row) {
  std::string out;
  for (size_t i = 0; i < row.size(); ++i) {
    if (i) out += ',';
    out += csv_field(row[i]);
  }
  out += '\n';
  return out;
}

CsvTable parse_csv(std::string_view text) {
  CsvTable t;
  std::vector<CsvRow> records;
  CsvRow rec;
  std::string field;
  bool quoted = false, any = false;
  size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          i += 2;
          continue;
        }
        quoted = false;
      } else {
        field += c;
      }
      ++i;
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      rec.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n') {
      rec.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(rec));
      rec.clear();
      any = false;
    } else if (c != '\r') {
      field += c;
      any = true;
    }
    ++i;
  }
  // A record without its newline was cut off: drop it.
  size_t cut = (any || !rec.empty() || !field.empty()) ? 1 : 0;
  if (records.empty()) {
    t.dropped = cut;
    return t;
  }
  t.header = std::move(records[0]);
  t.dropped = cut;
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.header.size()) {
      ++t.dropped;
      continue;
    }
    t.rows.push_back(std::move(records[r]));
  }
  return t;
}

bool read_csv_file(const std::string& path, CsvTable& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  out = parse_csv(ss.str());
  return true;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "";
  if (v == 0) return "0";  // no "-0"
  char buf[64];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {  // counts: 100000, not 1e+05
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool parse_number(std::string_view s, double& v) {
  if (s.empty()) return false;
  auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

}  // namespace antsar::sweep
