#pragma once

// A CSV file of the project's own making (episodes.csv, trajectories) read
// back as rows of text fields, with its header's column names; a file that
// is not one is refused naming the file and what was expected.

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hydestoc {

struct CsvTable {
  std::filesystem::path file;
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;

  /// The index of column `name`; refused if the file has none.
  std::size_t at(const std::string& name) const;
  /// The field as a number; refused if it is not one.
  double number(const std::string& text) const;
};

CsvTable read_csv_table(const std::filesystem::path& file);

}  // namespace hydestoc
