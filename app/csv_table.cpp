// Reading a numeric CSV (see csv_table.hpp).
#include "app/csv_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace pf::app {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  return cells;
}

double number_or_nan(const std::string& cell) {
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  return end != cell.c_str() ? value : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

CsvTable read_csv_table(const std::string& path) {
  CsvTable table;
  std::ifstream file(path);
  std::string line;
  if (!std::getline(file, line)) return table;
  table.columns = split(line);
  while (std::getline(file, line)) {
    std::vector<double> row;
    for (const std::string& cell : split(line)) row.push_back(number_or_nan(cell));
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace pf::app
