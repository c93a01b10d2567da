// CsvWriter (see csv_writer.hpp).
#include "app/csv_writer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace pf::app {

namespace {

std::string number_cell(double value) { return fmt::format("{:.9g}", value); }

}  // namespace

double as_written(double value) { return std::strtod(number_cell(value).c_str(), nullptr); }

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, bool append)
    : path_(path), columns_(columns.size()) {
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) throw std::runtime_error(fmt::format("cannot create {}: {}", path, std::strerror(errno)));
  if (!append) row_text(columns);
}

long CsvWriter::bytes() const { return std::ftell(file_); }

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::row(const std::vector<double>& values) {
  std::string line;
  std::vector<std::string> cells;
  for (double v : values) cells.push_back(number_cell(v));
  line = fmt::format("{}", fmt::join(cells, ","));
  if (values.size() != columns_) throw std::logic_error("CsvWriter: wrong number of columns");
  write_line(line);
}

void CsvWriter::row_text(const std::vector<std::string>& cells) {
  std::string line;
  line = fmt::format("{}", fmt::join(cells, ","));
  if (cells.size() != columns_) throw std::logic_error("CsvWriter: wrong number of columns");
  write_line(line);
}

void CsvWriter::write_line(const std::string& line) {
  const std::string text = line + "\n";
  // One write and a flush per row: a row is either in the file whole or not at all
  // up to what the kernel had accepted when a kill came.
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw std::runtime_error(fmt::format("cannot write {}: {}", path_, std::strerror(errno)));
}

}  // namespace pf::app
