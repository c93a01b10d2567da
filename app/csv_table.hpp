// A numeric CSV written by pipeflow read back: the header and the rows as numbers.
#pragma once

#include <string>
#include <vector>

namespace pf::app {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // cells that are not numbers read as NaN

  // Index of a column, or -1.
  int column(const std::string& name) const;
};

// An absent file reads as an empty table.
CsvTable read_csv_table(const std::string& path);

}  // namespace pf::app
