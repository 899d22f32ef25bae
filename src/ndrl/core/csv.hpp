// Numeric CSV files: a header row, then rows of numbers.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ndrl {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // [n_rows][header.size()]
};

// Reads a numeric CSV; a ragged row or a non-number is BadInput naming the file and line.
CsvTable read_numeric_csv(const std::filesystem::path& path);

// Formats a double so that it reads back exactly (shortest round-trip form).
std::string format_double(double value);
// The same for float32 values (shortest text that reads back to the same float).
std::string format_float(float value);

}  // namespace ndrl
