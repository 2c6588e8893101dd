#include "sim/base/csv_table.h"

#include <fmt/format.h>

#include <sstream>

#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

namespace hydestoc {
namespace {

/// The fields of a line, empty ones (at the end too) included.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t at = 0;
  for (std::size_t comma; (comma = line.find(',', at)) != std::string::npos; at = comma + 1)
    fields.push_back(line.substr(at, comma - at));
  fields.push_back(line.substr(at));
  return fields;
}

}  // namespace

std::size_t CsvTable::at(const std::string& name) const {
  const auto it = column.find(name);
  if (it == column.end())
    throw InputError(fmt::format("{}: expected a column '{}'", file.string(), name));
  return it->second;
}

double CsvTable::number(const std::string& text) const {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size())
      return v;
  } catch (const std::exception&) {
  }
  throw InputError(fmt::format("{}: expected a number, got '{}'", file.string(), text));
}

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::stringstream in(read_file(file));
  CsvTable csv;
  csv.file = file;
  std::string line;
  if (!std::getline(in, line))
    throw InputError(fmt::format("{}: empty, expected a header line", file.string()));
  const std::vector<std::string> header = split(line);
  for (std::size_t i = 0; i < header.size(); ++i)
    csv.column[header[i]] = i;
  // Columns renamed since: files written before are read under today's name.
  for (const auto& [old_name, name] : {std::pair{"controller", "rule"}}) {
    if (csv.column.count(old_name) && !csv.column.count(name))
      csv.column[name] = csv.column[old_name];
  }
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty())
      continue;
    csv.rows.push_back(split(line));
    if (csv.rows.back().size() != header.size()) {
      throw InputError(fmt::format("{}: line {}: expected {} fields, got {}", file.string(), n,
                                   header.size(), csv.rows.back().size()));
    }
  }
  return csv;
}

}  // namespace hydestoc
