// CsvTable: the comma-separated tables upanel writes (history.csv, sections.csv, chordwise.csv)
// and the reference data it is compared with, read for plotting. A header line names the columns;
// lines starting with '#' are comments (kept, for sources and labels); cells are numbers or text.
#pragma once

#include <string>
#include <vector>

namespace upanel::render {

class CsvTable {
 public:
  // False with "FILE:LINE: ..." for a missing file, no header, or a row of the wrong length.
  static bool Read(const std::string& path, CsvTable* table, std::string* error);
  static bool Parse(const std::string& text, const std::string& source, CsvTable* table,
                    std::string* error);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& comments() const { return comments_; }  // without the '#'
  int rows() const { return static_cast<int>(cells_.size()); }
  // Index of the column, or -1.
  int Find(const std::string& name) const;
  bool Has(const std::string& name) const { return Find(name) >= 0; }
  // The first of `names` that the table has, or "".
  std::string FirstOf(const std::vector<std::string>& names) const;
  // A column as numbers (NaN where a cell is not a number); empty for an unknown column.
  std::vector<double> Numbers(const std::string& name) const;
  const std::string& Text(int row, int column) const { return cells_[row][column]; }
  // The rows whose `column` cell equals `value` (text comparison), as a new table.
  CsvTable Where(const std::string& column, const std::string& value) const;
  // The distinct values of a column, in order of first appearance.
  std::vector<std::string> Distinct(const std::string& column) const;

 private:
  std::vector<std::string> columns_, comments_;
  std::vector<std::vector<std::string>> cells_;
};

}  // namespace upanel::render
