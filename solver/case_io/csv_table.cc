#include "solver/case_io/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace upanel {

namespace {

std::string Trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(Trimmed(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

bool ParseCsvNumber(const std::string& cell, double* value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE;
}

CsvTable CsvTable::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CsvError(path + ": cannot open the file");
  return Parse(in, path);
}

CsvTable CsvTable::Parse(std::istream& in, const std::string& source) {
  CsvTable table;
  table.source_ = source;
  std::string line;
  int number = 0;
  const auto at = [&](const std::string& what) {
    return CsvError(source + ":" + std::to_string(number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++number;
    const std::string t = Trimmed(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      table.comments_.push_back(Trimmed(t.substr(1)));
      continue;
    }
    std::vector<std::string> cells = Split(t);
    if (table.columns_.empty()) {
      for (const std::string& name : cells) {
        if (name.empty()) throw at("empty column name in the header");
        if (std::count(cells.begin(), cells.end(), name) > 1) {
          throw at("column '" + name + "' appears twice in the header");
        }
      }
      table.columns_ = std::move(cells);
      continue;
    }
    if (cells.size() != table.columns_.size()) {
      throw at("expected " + std::to_string(table.columns_.size()) + " cells, got " +
               std::to_string(cells.size()));
    }
    table.cells_.push_back(std::move(cells));
    table.lines_.push_back(number);
  }
  if (table.columns_.empty()) {
    throw CsvError(source + ": no header row (the file is empty or all comments)");
  }
  return table;
}

int CsvTable::Find(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(columns_.size()); ++i)
    if (columns_[i] == name) return i;
  return -1;
}

std::string CsvTable::FirstOf(const std::vector<std::string>& names) const {
  for (const std::string& n : names)
    if (Has(n)) return n;
  return "";
}

std::vector<double> CsvTable::Numbers(const std::string& name) const {
  const int c = Find(name);
  std::vector<double> out;
  if (c < 0) return out;
  out.reserve(cells_.size());
  for (const auto& row : cells_) {
    double v = 0.0;
    out.push_back(ParseCsvNumber(row[c], &v) ? v : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

std::vector<double> CsvTable::NumericColumn(const std::string& name) const {
  const int c = Find(name);
  if (c < 0) throw std::logic_error("CsvTable::NumericColumn: " + source_ + " has no column '" + name + "'");
  std::vector<double> out;
  out.reserve(cells_.size());
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    double v = 0.0;
    if (!ParseCsvNumber(cells_[r][c], &v)) {
      throw CsvError(source_ + ":" + std::to_string(lines_[r]) + ": column '" + name +
                     "': expected a number, got '" + cells_[r][c] + "'");
    }
    out.push_back(v);
  }
  return out;
}

CsvTable CsvTable::Where(const std::string& column, const std::string& value) const {
  CsvTable out;
  out.source_ = source_;
  out.columns_ = columns_;
  out.comments_ = comments_;
  const int c = Find(column);
  if (c < 0) return out;
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    if (cells_[r][c] != value) continue;
    out.cells_.push_back(cells_[r]);
    out.lines_.push_back(lines_[r]);
  }
  return out;
}

std::vector<std::string> CsvTable::Distinct(const std::string& column) const {
  std::vector<std::string> out;
  const int c = Find(column);
  if (c < 0) return out;
  for (const auto& row : cells_) {
    if (std::find(out.begin(), out.end(), row[c]) == out.end()) out.push_back(row[c]);
  }
  return out;
}

}  // namespace upanel
