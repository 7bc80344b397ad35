#include "solver/case_io/csv_row.h"

#include <cstdio>
#include <stdexcept>

namespace upanel {

CsvRow::CsvRow(std::vector<std::string> header)
    : header_(std::move(header)), cells_(header_.size()), set_(header_.size(), false) {}

CsvRow::CsvRow(std::span<const OutputColumn> columns, const std::vector<std::string>& extra)
    : CsvRow([&] {
        std::vector<std::string> names;
        for (const OutputColumn& c : columns) names.emplace_back(c.name);
        names.insert(names.end(), extra.begin(), extra.end());
        return names;
      }()) {}

void CsvRow::WriteHeader(std::ostream& out) const {
  for (std::size_t i = 0; i < header_.size(); ++i) out << (i ? "," : "") << header_[i];
  out << '\n';
}

std::size_t CsvRow::Index(std::string_view column) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == column) return i;
  }
  throw std::logic_error("CsvRow: no column '" + std::string(column) + "' in the header");
}

std::string FormatCsvNumber(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

void CsvRow::Set(std::string_view column, double value) { SetText(column, FormatCsvNumber(value)); }

void CsvRow::SetText(std::string_view column, const std::string& text) {
  const std::size_t i = Index(column);
  cells_[i] = text;
  set_[i] = true;
}

void CsvRow::Write(std::ostream& out) {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (!set_[i]) throw std::logic_error("CsvRow: column '" + header_[i] + "' has no value");
  }
  for (std::size_t i = 0; i < header_.size(); ++i) {
    out << (i ? "," : "") << cells_[i];
    set_[i] = false;
  }
  out << '\n';
}

}  // namespace upanel
