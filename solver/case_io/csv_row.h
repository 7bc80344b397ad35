// CsvRow: the rows of one table upanel writes. The header is fixed at construction (usually the
// output schema's column list, output_schema.h, plus any per-component columns); each row's cells
// are set by column name, in any order, and written in header order. Adding a column to the
// schema therefore cannot shift the cells after it: a cell left unset is a programmer error and
// Write throws std::logic_error naming it, as does setting a column the header does not have.
//
// Numbers are written with ten significant digits (%.10g), as in every upanel table; integers
// below 10^10 (step, wake_panels) come out exactly.
#pragma once

#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "solver/case_io/output_schema.h"

namespace upanel {

class CsvRow {
 public:
  explicit CsvRow(std::vector<std::string> header);
  // The schema's columns, in order, and then `extra` names.
  explicit CsvRow(std::span<const OutputColumn> columns, const std::vector<std::string>& extra = {});

  const std::vector<std::string>& header() const { return header_; }
  // "name,name,...\n".
  void WriteHeader(std::ostream& out) const;

  void Set(std::string_view column, double value);
  void Set(const OutputColumn& column, double value) { Set(column.name, value); }
  void SetText(std::string_view column, const std::string& text);
  void SetText(const OutputColumn& column, const std::string& text) { SetText(column.name, text); }
  // Writes the cells in header order and clears them for the next row.
  void Write(std::ostream& out);

 private:
  std::size_t Index(std::string_view column) const;

  std::vector<std::string> header_;
  std::vector<std::string> cells_;
  std::vector<bool> set_;
};

// A number as the tables write it: %.10g.
std::string FormatCsvNumber(double value);

}  // namespace upanel
