#include "render/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace upanel::render {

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

bool CsvTable::Read(const std::string& path, CsvTable* table, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = path + ": cannot open";
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path, table, error);
}

bool CsvTable::Parse(const std::string& text, const std::string& source, CsvTable* table,
                     std::string* error) {
  *table = CsvTable();
  std::stringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = Trimmed(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      table->comments_.push_back(Trimmed(t.substr(1)));
      continue;
    }
    std::vector<std::string> cells = Split(t);
    if (table->columns_.empty()) {
      table->columns_ = std::move(cells);
      continue;
    }
    if (cells.size() != table->columns_.size()) {
      if (error)
        *error = source + ":" + std::to_string(number) + ": expected " +
                 std::to_string(table->columns_.size()) + " cells, got " +
                 std::to_string(cells.size());
      return false;
    }
    table->cells_.push_back(std::move(cells));
  }
  if (table->columns_.empty()) {
    if (error) *error = source + ": no header line";
    return false;
  }
  return true;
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
    const char* s = row[c].c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    out.push_back(end != s && *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

CsvTable CsvTable::Where(const std::string& column, const std::string& value) const {
  CsvTable out;
  out.columns_ = columns_;
  out.comments_ = comments_;
  const int c = Find(column);
  if (c < 0) return out;
  for (const auto& row : cells_)
    if (row[c] == value) out.cells_.push_back(row);
  return out;
}

std::vector<std::string> CsvTable::Distinct(const std::string& column) const {
  std::vector<std::string> out;
  const int c = Find(column);
  if (c < 0) return out;
  for (const auto& row : cells_) {
    bool seen = false;
    for (const std::string& v : out) seen = seen || v == row[c];
    if (!seen) out.push_back(row[c]);
  }
  return out;
}

}  // namespace upanel::render
