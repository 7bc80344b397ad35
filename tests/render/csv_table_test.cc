// CsvTable, the project's one CSV reader (solver/case_io/csv_table.h), reads upanel's output
// tables and reference data for plotting; a malformed table is reported with file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "solver/case_io/csv_table.h"

namespace upanel {
namespace {

// The CsvError message `text` gives, or "(no error)".
std::string ErrorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    CsvTable::Parse(in, "h.csv");
  } catch (const CsvError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CsvTable, ReadsHeaderCommentsNumbersAndText) {
  std::istringstream in("# label: Theodorsen (1935)\n\nk, CL_amp ,surface\n0.1,5.3,upper\n"
                        "0.2,n/a,lower\n");
  const CsvTable t = CsvTable::Parse(in, "ref.csv");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"k", "CL_amp", "surface"}));
  EXPECT_EQ(t.comments(), std::vector<std::string>{"label: Theodorsen (1935)"});
  EXPECT_EQ(t.rows(), 2);
  EXPECT_EQ(t.Line(1), 5);
  const std::vector<double> cl = t.Numbers("CL_amp");
  EXPECT_EQ(cl[0], 5.3);
  EXPECT_TRUE(std::isnan(cl[1]));
  EXPECT_TRUE(t.Numbers("nope").empty());
  EXPECT_EQ(t.Where("surface", "lower").Numbers("k"), std::vector<double>{0.2});
  EXPECT_EQ(t.Distinct("surface"), (std::vector<std::string>{"upper", "lower"}));
  EXPECT_EQ(t.FirstOf({"CL_wind", "CL_amp"}), "CL_amp");
}

TEST(CsvTable, ARowOfTheWrongLengthNamesFileAndLine) {
  EXPECT_EQ(ErrorOf("a,b\n1,2\n3\n"), "h.csv:3: expected 2 cells, got 1");
  EXPECT_THROW(CsvTable::Read("/nonexistent/h.csv"), CsvError);
}

TEST(CsvTable, ABadHeaderOrANonNumberWhereANumberMustBeNamesFileAndLine) {
  EXPECT_EQ(ErrorOf("# c\n\na,,b\n"), "h.csv:3: empty column name in the header");
  EXPECT_EQ(ErrorOf("a,b,a\n"), "h.csv:1: column 'a' appears twice in the header");
  EXPECT_EQ(ErrorOf("# only a comment\n"), "h.csv: no header row (the file is empty or all comments)");
  std::istringstream in("a,b\n1,2\n\n3,x\n");
  const CsvTable t = CsvTable::Parse(in, "h.csv");
  EXPECT_EQ(t.NumericColumn("a"), (std::vector<double>{1, 3}));
  try {
    t.NumericColumn("b");
    ADD_FAILURE() << "a text cell read as a number";
  } catch (const CsvError& e) {
    EXPECT_STREQ(e.what(), "h.csv:4: column 'b': expected a number, got 'x'");
  }
}

}  // namespace
}  // namespace upanel
