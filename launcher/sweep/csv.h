// RFC 4180 CSV: fields with a comma, quote or newline are quoted, quotes
// doubled; rows end with "\n". The reader drops an incomplete last record
// (a file cut off mid-write) and reports how many rows it dropped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace antsar::sweep {

using CsvRow = std::vector<std::string>;

std::string csv_field(std::string_view s);
std::string csv_line(const CsvRow& row);  // with the trailing "\n"

struct CsvTable {
  CsvRow header;
  std::vector<CsvRow> rows;
  size_t dropped = 0;  // records cut off or of the wrong width
};
// Parses CSV text; the first record is the header. Records with a field
// count different from the header's, and a last record without its "\n",
// are dropped (counted in `dropped`).
CsvTable parse_csv(std::string_view text);
// Reads a file; false if it does not exist or cannot be read.
bool read_csv_file(const std::string& path, CsvTable& out);

// The shortest text that reads back as the same double ("" for NaN);
// whole numbers below 1e15 without an exponent.
std::string format_number(double v);
// Parses a number written by format_number; false if empty or not a number.
bool parse_number(std::string_view s, double& v);

}  // namespace antsar::sweep
