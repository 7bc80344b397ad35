#include "fit/history_table.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <utility>

#include "fit/fit_error.h"

namespace upanel::fit {
namespace {

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// Accepts what strtod accepts for a whole field ("nan" and "inf" included, so a history cut
// short by a non-physical state still reads; the fits then refuse non-finite data).
bool ParseNumber(const std::string& field, double* value) {
  if (field.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE;
}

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
  HistoryTable table;
  table.source_ = source;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed.front() == '#') {
      if (!have_header) table.comments_.push_back(trimmed.substr(1));
      continue;
    }
    std::vector<std::string> fields = SplitFields(trimmed);
    if (!have_header) {
      for (const auto& name : fields) {
        if (name.empty()) {
          throw FitError(source + ":" + std::to_string(line_number) + ": empty column name in the header");
        }
        if (std::count(fields.begin(), fields.end(), name) > 1) {
          throw FitError(source + ":" + std::to_string(line_number) + ": column '" + name +
                         "' appears twice in the header");
        }
      }
      table.names_ = std::move(fields);
      table.columns_.assign(table.names_.size(), {});
      have_header = true;
      continue;
    }
    if (fields.size() != table.names_.size()) {
      throw FitError(source + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                     " values for " + std::to_string(table.names_.size()) + " columns");
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double v = 0.0;
      if (!ParseNumber(fields[i], &v)) {
        throw FitError(source + ":" + std::to_string(line_number) + ": column '" + table.names_[i] +
                       "': expected a number, got '" + fields[i] + "'");
      }
      table.columns_[i].push_back(v);
    }
  }
  if (!have_header) throw FitError(source + ": no header row (the file is empty or all comments)");
  return table;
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
  for (const auto& c : comments_) out << '#' << c << '\n';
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
