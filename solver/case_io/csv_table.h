// CsvTable: the one reader of the comma-separated tables upanel writes (history.csv,
// sections.csv, chordwise.csv, wake_vortices.csv, fit_KIND.csv) and of the reference data they
// are compared with (tests/data, gallery/). fit's HistoryTable and render's charts both read
// through it, so every table is read by the same rules:
//   - lines whose first non-blank character is '#' are comments, kept (trimmed, without the '#')
//     for sources and labels ("# label: ..."); blank lines are skipped;
//   - the first other line is the header: comma-separated column names, none empty, none twice;
//   - every later line is a row with one cell per column; cells are trimmed of spaces, tabs and
//     '\r', and are numbers or text.
// Anything else throws CsvError with "FILE:LINE: ..." (a row of the wrong length, a bad header, a
// cell that must be a number and is not) or "FILE: ..." (no such file, no header).
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "solver/case_io/csv_error.h"

namespace upanel {

class CsvTable {
 public:
  CsvTable() = default;

  static CsvTable Read(const std::string& path);
  // Text already open; `source` names it in messages.
  static CsvTable Parse(std::istream& in, const std::string& source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& comments() const { return comments_; }
  int rows() const { return static_cast<int>(cells_.size()); }
  // Index of the column, or -1.
  int Find(const std::string& name) const;
  bool Has(const std::string& name) const { return Find(name) >= 0; }
  // The first of `names` that the table has, or "".
  std::string FirstOf(const std::vector<std::string>& names) const;
  const std::string& Text(int row, int column) const { return cells_[row][column]; }
  // The line of the source a row was read from (1-based).
  int Line(int row) const { return lines_[row]; }

  // A column as numbers, NaN where a cell is not one (plotting leaves those points out); empty
  // for an unknown column.
  std::vector<double> Numbers(const std::string& name) const;
  // A column that must be numeric throughout: CsvError "FILE:LINE: column 'NAME': expected a
  // number, got 'CELL'" at the first cell that is not ("nan" and "inf" are numbers, so a history
  // cut short by a non-physical state still reads). The column must exist.
  std::vector<double> NumericColumn(const std::string& name) const;

  // The rows whose `column` cell equals `value` (text comparison), as a new table.
  CsvTable Where(const std::string& column, const std::string& value) const;
  // The distinct values of a column, in order of first appearance.
  std::vector<std::string> Distinct(const std::string& column) const;

 private:
  std::string source_;
  std::vector<std::string> columns_, comments_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

// A whole cell as a finite or non-finite double, as strtod reads it; false for anything else
// (empty, trailing text, out of range).
bool ParseCsvNumber(const std::string& cell, double* value);

}  // namespace upanel
