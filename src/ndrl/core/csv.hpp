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

// A CSV of text cells, e.g. a results file whose first columns name a model or a policy. No
// quoting: the files ndrl writes never need it.
struct TextCsv {
  std::filesystem::path source;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // [n_rows][header.size()]
  std::vector<std::size_t> line_numbers;       // of each row in the file, for messages
  // Index of the column named `name`; BadInput naming the file and the header if there is none.
  std::size_t column(const std::string& name) const;
};

// Reads a text CSV; a ragged row is BadInput naming the file and line.
TextCsv read_text_csv(const std::filesystem::path& path);

// A text cell for a CSV row: quoted (RFC 4180) when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& text);

// Formats a double so that it reads back exactly (shortest round-trip form).
std::string format_double(double value);
// The same for float32 values (shortest text that reads back to the same float).
std::string format_float(float value);

}  // namespace ndrl
