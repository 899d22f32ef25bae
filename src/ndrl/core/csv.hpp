// Numeric CSV files: a header row, then rows of numbers.
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <type_traits>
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

namespace csv_detail {
inline void append(std::vector<std::string>& out, const std::string& text) { out.push_back(csv_field(text)); }
inline void append(std::vector<std::string>& out, const char* text) { out.push_back(csv_field(text)); }
inline void append(std::vector<std::string>& out, double value) { out.push_back(format_double(value)); }
inline void append(std::vector<std::string>& out, float value) { out.push_back(format_float(value)); }
template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
void append(std::vector<std::string>& out, I value) {
  out.push_back(fmt::format("{}", value));
}
template <class T>
void append(std::vector<std::string>& out, const std::vector<T>& values) {
  for (const auto& v : values) append(out, v);
}
}  // namespace csv_detail

// One CSV row, newline-terminated: text as csv_field cells, doubles and floats in their shortest
// round-trip form (format_double, format_float), integers in decimal, and a vector as one cell
// per element. Booleans are refused: say at the call what the file writes for them. csv_cells:
// the same without the newline.
template <class... T>
std::string csv_cells(const T&... values) {
  static_assert(sizeof...(T) > 0, "csv_row: no values");
  std::vector<std::string> cells;
  (csv_detail::append(cells, values), ...);
  return fmt::format("{}", fmt::join(cells, ","));
}
template <class... T>
std::string csv_row(const T&... values) {
  return csv_cells(values...) + "\n";
}

}  // namespace ndrl
