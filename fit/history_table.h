// HistoryTable: a numeric CSV table as upanel writes history.csv, read whole into memory.
//
// Read and Parse go through the project's one CSV reader (CsvTable, solver/case_io/csv_table.h):
// '#' comment lines (kept in `comments`, trimmed, without the '#'), one header row of column
// names, then rows with one value per column; blank lines, '\r' line ends and spaces around
// fields are tolerated. Here every cell must be a number ("nan" and "inf" included); anything
// else is a FitError with file:line. The reference CSVs under tests/data (source header in '#'
// lines) have the same shape and are read with this class too.
//
// Column lookup is by name; the names upanel writes are the output schema's
// (solver/case_io/output_schema.h). A missing name is an input error, not a programmer error:
// Column() throws FitError naming the file, the missing column and the columns that are there.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <iosfwd>
#include <string>
#include <vector>

namespace upanel::fit {

class HistoryTable {
 public:
  HistoryTable() = default;
  // A table built in memory (synthetic histories in tests, data passed to the command). All
  // columns must have the same length; `source` names the table in messages.
  HistoryTable(std::string source, std::vector<std::string> names,
               std::vector<std::vector<double>> columns);

  // Reads a file; throws FitError when it cannot be opened or parsed (file:line in the message).
  static HistoryTable Read(const std::string& path);
  // Parses text already open; `source` names it in messages.
  static HistoryTable Parse(std::istream& in, const std::string& source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& comments() const { return comments_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }

  bool Has(const std::string& name) const;
  // The column called `name`; throws FitError if there is none.
  const std::vector<double>& Column(const std::string& name) const;
  // The first of `candidates` that the table has; throws FitError listing all of them if none.
  std::string FirstPresent(std::initializer_list<const char*> candidates,
                           const std::string& what) const;
  // "a, b, c": the column names, for messages.
  std::string NameList() const;

  // Writes the table back in the same format ("# " comments, header, rows; shortest round-trip
  // numbers), so tests and tools can produce history-shaped files.
  void Write(std::ostream& out) const;

  std::vector<std::string>& mutable_comments() { return comments_; }

 private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::string> comments_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace upanel::fit
