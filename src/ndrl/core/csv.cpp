#include "ndrl/core/csv.hpp"

#include <charconv>
#include <sstream>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl {
namespace {
std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
}  // namespace

TextCsv read_text_csv(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  TextCsv table;
  table.source = path;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto cells = split_line(line);
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size())
      throw BadInput(path.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                     " values, the header has " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(cells));
    table.line_numbers.push_back(line_no);
  }
  if (table.header.empty()) throw BadInput(path.string() + ": empty file, expected a header row");
  return table;
}

std::size_t TextCsv::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string names;
  for (const auto& h : header) names += (names.empty() ? "" : ",") + h;
  throw BadInput(source.string() + ": no column '" + name + "' (header: " + names + ")");
}

CsvTable read_numeric_csv(const std::filesystem::path& path) {
  const TextCsv text = read_text_csv(path);
  CsvTable table;
  table.header = text.header;
  for (std::size_t r = 0; r < text.rows.size(); ++r) {
    std::vector<double> row;
    for (std::size_t i = 0; i < text.rows[r].size(); ++i) {
      double v = 0.0;
      const auto& c = text.rows[r][i];
      const auto result = std::from_chars(c.data(), c.data() + c.size(), v);
      if (result.ec != std::errc() || result.ptr != c.data() + c.size())
        throw BadInput(path.string() + ":" + std::to_string(text.line_numbers[r]) + ": column '" + table.header[i] + "' = '" + c +
                       "' is not a number");
      row.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string format_double(double value) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string format_float(float value) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

}  // namespace ndrl
