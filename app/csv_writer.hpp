// CsvWriter: a CSV file written row by row, each row flushed whole so that a
// killed run leaves only complete rows.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace pf::app {

// A number as row() writes it (9 significant digits) and a CSV reader reads it back: what a
// summary computed from kept rows must use for a resumed run, which reads the first part's rows
// back from the file, to give the same values as an uninterrupted one.
double as_written(double value);

class CsvWriter {
 public:
  // `append`: continue an existing file (a resumed run) without a new header.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, bool append = false);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const std::vector<double>& values);
  // A row of preformatted cells (mixed text and numbers).
  void row_text(const std::vector<std::string>& cells);
  const std::string& path() const { return path_; }
  // Bytes in the file so far (where a resumed run cuts it back to).
  long bytes() const;

 private:
  void write_line(const std::string& line);

  std::string path_;
  std::size_t columns_;
  std::FILE* file_ = nullptr;
};

}  // namespace pf::app
