#include "fit/history_table.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <istream>
#include <ostream>
#include <utility>

#include "fit/fit_error.h"
#include "solver/case_io/csv_table.h"

namespace upanel::fit {
namespace {

std::string FormatNumber(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

}  // namespace

HistoryTable::HistoryTable(std::string source, std::vector<std::string> names,
                           std::vector<std::vector<double>> columns)
    : source_(std::move(source)), names_(std::move(names)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size()) {
    throw FitError(source_ + ": " + std::to_string(names_.size()) + " column names for " +
                   std::to_string(columns_.size()) + " columns");
  }
  for (const auto& c : columns_) {
    if (c.size() != columns_.front().size()) {
      throw FitError(source_ + ": columns of different lengths");
    }
  }
}

HistoryTable HistoryTable::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FitError(path + ": cannot open the history file");
  return Parse(in, path);
}

HistoryTable HistoryTable::Parse(std::istream& in, const std::string& source) {
  try {
    const CsvTable csv = CsvTable::Parse(in, source);
    HistoryTable table;
    table.source_ = source;
    table.names_ = csv.columns();
    table.comments_ = csv.comments();
    for (const std::string& name : table.names_) table.columns_.push_back(csv.NumericColumn(name));
    return table;
  } catch (const CsvError& e) {
    throw FitError(e.what());
  }
}

bool HistoryTable::Has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& HistoryTable::Column(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    throw FitError(source_ + ": no column '" + name + "'; the columns are: " + NameList());
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

std::string HistoryTable::FirstPresent(std::initializer_list<const char*> candidates,
                                       const std::string& what) const {
  std::string tried;
  for (const char* c : candidates) {
    if (Has(c)) return c;
    tried += (tried.empty() ? "'" : ", '") + std::string(c) + "'";
  }
  throw FitError(source_ + ": no " + what + " column (looked for " + tried +
                 "); the columns are: " + NameList() + " (name one with --column)");
}

std::string HistoryTable::NameList() const {
  std::string list;
  for (const auto& n : names_) list += (list.empty() ? "" : ", ") + n;
  return list;
}

void HistoryTable::Write(std::ostream& out) const {
  for (const auto& c : comments_) out << "# " << c << '\n';
  for (std::size_t i = 0; i < names_.size(); ++i) out << (i ? "," : "") << names_[i];
  out << '\n';
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      out << (i ? "," : "") << FormatNumber(columns_[i][r]);
    }
    out << '\n';
  }
}

}  // namespace upanel::fit
