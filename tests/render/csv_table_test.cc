// CsvTable reads upanel's output tables and reference data for plotting.
#include <gtest/gtest.h>

#include <cmath>

#include "render/csv_table.h"

namespace upanel::render {
namespace {

TEST(CsvTable, ReadsHeaderCommentsNumbersAndText) {
  CsvTable t;
  std::string error;
  ASSERT_TRUE(CsvTable::Parse("# label: Theodorsen (1935)\n\nk, CL_amp ,surface\n0.1,5.3,upper\n"
                              "0.2,n/a,lower\n",
                              "ref.csv", &t, &error))
      << error;
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"k", "CL_amp", "surface"}));
  EXPECT_EQ(t.comments(), std::vector<std::string>{"label: Theodorsen (1935)"});
  EXPECT_EQ(t.rows(), 2);
  const std::vector<double> cl = t.Numbers("CL_amp");
  EXPECT_EQ(cl[0], 5.3);
  EXPECT_TRUE(std::isnan(cl[1]));
  EXPECT_TRUE(t.Numbers("nope").empty());
  EXPECT_EQ(t.Where("surface", "lower").Numbers("k"), std::vector<double>{0.2});
  EXPECT_EQ(t.Distinct("surface"), (std::vector<std::string>{"upper", "lower"}));
  EXPECT_EQ(t.FirstOf({"CL_wind", "CL_amp"}), "CL_amp");
}

TEST(CsvTable, ARowOfTheWrongLengthNamesFileAndLine) {
  CsvTable t;
  std::string error;
  EXPECT_FALSE(CsvTable::Parse("a,b\n1,2\n3\n", "h.csv", &t, &error));
  EXPECT_EQ(error, "h.csv:3: expected 2 cells, got 1");
  EXPECT_FALSE(CsvTable::Read("/nonexistent/h.csv", &t, &error));
}

}  // namespace
}  // namespace upanel::render
