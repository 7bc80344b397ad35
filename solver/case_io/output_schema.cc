#include "solver/case_io/output_schema.h"

namespace upanel {

namespace {

constexpr std::string_view kComponentCLPrefix = "CL_wind[";

}  // namespace

std::string ComponentCLColumn(const std::string& component) {
  return std::string(kComponentCLPrefix) + component + "]";
}

namespace {
std::string_view RotorPrefix(const OutputColumn& column) {  // "CT[" of "CT[NAME]"
  const std::string_view pattern = column.name;
  return pattern.substr(0, pattern.find('[') + 1);
}
}  // namespace

std::string RotorColumn(const OutputColumn& column, const std::string& name) {
  return std::string(RotorPrefix(column)) + name + "]";
}

std::string RotorOfColumn(const OutputColumn& column, std::string_view name) {
  const std::string_view prefix = RotorPrefix(column);
  if (name.size() <= prefix.size() + 1 || !name.starts_with(prefix) || name.back() != ']') return "";
  return std::string(name.substr(prefix.size(), name.size() - prefix.size() - 1));
}

bool IsComponentCLColumn(std::string_view name) {
  return name.size() > kComponentCLPrefix.size() + 1 && name.starts_with(kComponentCLPrefix) &&
         name.back() == ']';
}

const OutputColumn* FindOutputColumn(std::string_view name) {
  if (IsComponentCLColumn(name)) return &columns::kComponentCL;
  if (name == columns::kRevolutions.name) return &columns::kRevolutions;
  if (name == columns::kROverR.name) return &columns::kROverR;
  for (const OutputColumn* c : {&columns::kRotorCT, &columns::kRotorCQ, &columns::kRotorCP, &columns::kRotorFM})
    if (!RotorOfColumn(*c, name).empty()) return c;
  for (std::span<const OutputColumn> table :
       {std::span<const OutputColumn>(kHistory3DColumns), std::span<const OutputColumn>(kHistory2DColumns),
        std::span<const OutputColumn>(kSectionColumns), std::span<const OutputColumn>(kChordwiseColumns),
        std::span<const OutputColumn>(kRotorChordwiseColumns),
        std::span<const OutputColumn>(kSpanwiseColumns),
        std::span<const OutputColumn>(kWakeVortexColumns)}) {
    for (const OutputColumn& c : table) {
      if (name == c.name) return &c;
    }
  }
  return nullptr;
}

void WriteColumnComments(std::ostream& out, std::span<const OutputColumn> columns) {
  for (const OutputColumn& c : columns) {
    out << "# " << c.name;
    if (*c.unit != '\0') out << " [" << c.unit << "]";
    out << ": " << c.meaning << '\n';
  }
}

}  // namespace upanel
