// The output schema (solver/case_io/output_schema.h) is what the run folder holds: every table's
// header row and its column comment lines come from it, columns of one name agree on their unit
// and their name says it, a row's cells go in header order whatever order they are set in, and
// summary.json carries full-precision numbers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "solver/case_io/case_file.h"
#include "solver/case_io/csv_row.h"
#include "solver/case_io/csv_table.h"
#include "solver/case_io/output_schema.h"
#include "solver/case_io/run_driver.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

std::vector<std::string> Names(std::span<const OutputColumn> columns) {
  std::vector<std::string> names;
  for (const OutputColumn& c : columns) names.emplace_back(c.name);
  return names;
}

// The table's header cells and its comment lines.
struct Table {
  std::vector<std::string> header;
  std::string comments;
};

Table ReadTable(const fs::path& p) {
  Table t;
  for (const std::string& line : Lines(ReadFile(p))) {
    if (!line.empty() && line[0] == '#') {
      t.comments += line + "\n";
    } else if (t.header.empty()) {
      t.header = Split(line);
    }
  }
  return t;
}

// The header is the schema's columns (then `extra`), each documented by its comment line.
void ExpectSchemaTable(const fs::path& p, std::span<const OutputColumn> columns,
                       const std::vector<std::string>& extra = {}) {
  const Table t = ReadTable(p);
  std::vector<std::string> expected = Names(columns);
  expected.insert(expected.end(), extra.begin(), extra.end());
  EXPECT_EQ(t.header, expected) << p;
  std::ostringstream lines;
  WriteColumnComments(lines, columns);
  EXPECT_NE(t.comments.find(lines.str()), std::string::npos) << p << ":\n" << t.comments;
}

TEST(OutputSchema, EveryTableOfA3DAndA2DRunIsTheSchemasWithItsComments) {
  ScratchDir scratch;
  RunOptions options;
  options.out_dir = (scratch / "wing").string();
  RunCase(LoadCase(CaseData("coarse_wing.yaml")), options);
  const fs::path wing = scratch / "wing";
  ExpectSchemaTable(wing / output_files::kHistory, kHistory3DColumns,
                    {ComponentCLColumn("wing"), ComponentCLColumn("pod")});
  EXPECT_NE(ReadFile(wing / output_files::kHistory).find("# CL_wind[NAME] [-]: "), std::string::npos);
  ExpectSchemaTable(wing / output_files::kSections, kSectionColumns);
  ExpectSchemaTable(wing / output_files::kSectionsHistory, kSectionColumns);
  ExpectSchemaTable(wing / output_files::kChordwise, kChordwiseColumns);

  options.out_dir = (scratch / "airfoil").string();
  RunCase(LoadCase(CaseData("coarse_2d.yaml")), options);
  const fs::path airfoil = scratch / "airfoil";
  ExpectSchemaTable(airfoil / output_files::kHistory, kHistory2DColumns);
  ExpectSchemaTable(airfoil / output_files::kChordwise, kChordwiseColumns);
  ExpectSchemaTable(airfoil / output_files::kWakeVortices, kWakeVortexColumns);
}

// spanwise.csv of a thick rectangular wing (and a sphere, which has no strips): every strip
// reaches a mid-chord station, each with an upper and a lower row, the semispan the tip's.
TEST(OutputSchema, SpanwiseCutOfAThickWingHasBothSidesOfEveryStrip) {
  ScratchDir scratch;
  RunOptions options;
  options.out_dir = (scratch / "wing").string();
  RunCase(LoadCase(CaseData("coarse_wing.yaml"), {"simulation.steps=3", "outputs.spanwise_stations=[0.5, 7]"}),
          options);
  const fs::path file = scratch / "wing" / output_files::kSpanwise;
  ExpectSchemaTable(file, kSpanwiseColumns);
  const CsvTable t = CsvTable::Read(file.string());
  ASSERT_EQ(t.rows(), 2 * 6);  // x = 7 m is behind the wing: no rows
  const std::vector<double> s = t.NumericColumn(columns::kSemispan.name),
                            eta = t.NumericColumn(columns::kEtaLocal.name),
                            y = t.NumericColumn(columns::kSpanStation.name),
                            cp = t.NumericColumn(columns::kCp.name);
  for (int i = 0; i < t.rows(); ++i) {
    EXPECT_EQ(t.Text(i, t.Find(columns::kComponent.name)), "wing");
    EXPECT_EQ(t.Text(i, t.Find(columns::kSurface.name)), i % 2 == 0 ? "upper" : "lower");
    EXPECT_NEAR(s[i], 3.0, 1e-9);
    EXPECT_NEAR(eta[i], y[i] / 3.0, 1e-9);
    if (i % 2 == 1) EXPECT_GT(cp[i], cp[i - 1]);  // lower over upper at 5 deg
  }
}

// A rotor case's section tables end with r_over_R; rotor_chordwise.csv is its own table, whose
// cp_local is chordwise.csv's cp (on V_ref) rescaled to the local speed: at r/R 1 (outboard of
// the last strip centre, so that strip alone) and at the tip strip's span station the two files
// cut the same strip of blade 1.
TEST(OutputSchema, ARotorCaseWritesRadialStationsAndCpOnTheLocalSpeed) {
  ScratchDir scratch;
  RunOptions options;
  options.out_dir = (scratch / "rotor").string();
  const Case c = LoadCase(CaseData("coarse_rotor_hover.yaml"),
                          {"simulation.steps=3", "outputs.sections=true", "outputs.sections_every=1",
                           "outputs.rotor_stations=[0.5, 1]"});
  const double radius = c.FirstRotor()->radius;
  RunCase(c, options);
  const fs::path rotor = scratch / "rotor";
  ExpectSchemaTable(rotor / output_files::kSections, kSectionColumns, {columns::kROverR.name});
  ExpectSchemaTable(rotor / output_files::kSectionsHistory, kSectionColumns, {columns::kROverR.name});
  ExpectSchemaTable(rotor / output_files::kRotorChordwise, kRotorChordwiseColumns);
  EXPECT_NE(ReadFile(rotor / output_files::kRotorChordwise).find("# cp_local is on the section's local speed"),
            std::string::npos);

  const CsvTable sections = CsvTable::Read((rotor / output_files::kSections).string());
  const std::vector<double> span = sections.NumericColumn(columns::kSpanStation.name),
                            r_over_radius = sections.NumericColumn(columns::kROverR.name);
  ASSERT_EQ(sections.rows(), 12);  // 2 blades x 6 strips
  for (int i = 0; i < sections.rows(); ++i)
    EXPECT_NEAR(r_over_radius[i], span[i] / radius, 1e-9);  // ten digits in the table

  const CsvTable cut = CsvTable::Read((rotor / output_files::kRotorChordwise).string());
  ASSERT_EQ(cut.rows(), 2 * 2 * 12);  // stations x blades x panels a strip
  const CsvTable tip = cut.Where(columns::kROverR.name, "1").Where(columns::kComponent.name, "rotor.blade1");
  ASSERT_EQ(tip.rows(), 12);
  const double tip_strip = tip.NumericColumn(columns::kStripInner.name)[0];
  EXPECT_EQ(tip.NumericColumn(columns::kStripOuter.name)[0], tip_strip);
  EXPECT_DOUBLE_EQ(tip_strip, span[5]);

  options.out_dir = (scratch / "tip").string();
  RunCase(LoadCase(CaseData("coarse_rotor_hover.yaml"),
                   {"simulation.steps=3", "outputs.chordwise_stations=[" + FormatCsvNumber(tip_strip) + "]"}),
          options);
  const CsvTable on_tip_speed = CsvTable::Read((scratch / "tip" / output_files::kChordwise).string());
  ASSERT_EQ(on_tip_speed.rows(), 12);
  const double v_ref = c.reference.speed;
  const std::vector<double> cp = on_tip_speed.NumericColumn(columns::kCp.name),
                            cp_local = tip.NumericColumn(columns::kCpLocal.name),
                            speed = tip.NumericColumn(columns::kStationSpeed.name);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(on_tip_speed.Text(k, on_tip_speed.Find(columns::kSurface.name)),
              tip.Text(k, tip.Find(columns::kSurface.name)));
    EXPECT_NEAR(cp_local[k] * speed[k] * speed[k], cp[k] * v_ref * v_ref, 1e-8 * v_ref * v_ref) << k;
  }
  EXPECT_LT(speed[0], v_ref);  // the tip strip's centre is inboard of the tip
}

TEST(OutputSchema, ColumnsOfOneNameShareTheUnitTheirNameCarries) {
  const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_deg_s", "deg/s"}, {"_m2_s", "m^2/s"}, {"_m_s", "m/s"}, {"_deg", "deg"}, {"_m", "m"},
      {"_s", "s"}};
  for (std::span<const OutputColumn> table :
       {std::span<const OutputColumn>(kHistory3DColumns), std::span<const OutputColumn>(kHistory2DColumns),
        std::span<const OutputColumn>(kSectionColumns), std::span<const OutputColumn>(kChordwiseColumns),
        std::span<const OutputColumn>(kRotorChordwiseColumns),
        std::span<const OutputColumn>(kSpanwiseColumns),
        std::span<const OutputColumn>(kWakeVortexColumns)}) {
    for (const OutputColumn& c : table) {
      const OutputColumn* found = FindOutputColumn(c.name);
      ASSERT_NE(found, nullptr) << c.name;
      EXPECT_STREQ(found->unit, c.unit) << c.name;
      EXPECT_STRNE(c.meaning, "") << c.name;
      const std::string name = c.name;
      for (const auto& [suffix, unit] : suffixes) {
        if (name.size() > suffix.size() && name.ends_with(suffix)) {
          EXPECT_EQ(unit, c.unit) << c.name;
          break;
        }
      }
    }
  }
  EXPECT_EQ(FindOutputColumn("CL_wind[wing]"), &columns::kComponentCL);
  EXPECT_EQ(FindOutputColumn("no_such_column"), nullptr);
}

TEST(CsvRow, WritesCellsInHeaderOrderWhateverOrderTheyAreSetIn) {
  CsvRow row(kWakeVortexColumns, {"extra"});
  std::ostringstream out;
  row.WriteHeader(out);
  row.SetText("extra", "text");
  row.Set(columns::kWakeVortexCirculation, 0.125);
  row.Set(columns::kWakeZ, -2.0);
  row.Set(columns::kWakeX, 1.0 / 3.0);
  row.Write(out);
  EXPECT_EQ(out.str(), "x_m,z_m,circulation_m2_s,extra\n0.3333333333,-2,0.125,text\n");
}

TEST(CsvRow, ACellLeftUnsetOrAColumnNotInTheHeaderIsAProgrammerError) {
  CsvRow row(kWakeVortexColumns);
  row.Set(columns::kWakeX, 1.0);
  std::ostringstream out;
  try {
    row.Write(out);
    ADD_FAILURE() << "a row with unset cells was written";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "CsvRow: column 'z_m' has no value");
  }
  EXPECT_THROW(row.Set("CDi_trefftz", 0.0), std::logic_error);
}

TEST(OutputSchema, SummaryJsonNumbersReadBackToTheRunsDoubles) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  ASSERT_EQ(RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--quiet",
                       "--set", "simulation.steps=2", "--set", "simulation.time_step=0.0123456789012345"},
                      scratch)
                .exit_code,
            0);
  const std::string summary = ReadFile(out / output_files::kSummary);
  EXPECT_EQ(std::strtod(JsonValue(summary, "time_step_s").c_str(), nullptr), 0.0123456789012345);
  const Case resolved = LoadCase((out / output_files::kCase).string());
  EXPECT_EQ(std::strtod(JsonValue(summary, "area_m2").c_str(), nullptr), resolved.reference.area);
  EXPECT_EQ(JsonValue(summary, "final_time_s"), "0.024691357802469");
}

}  // namespace
}  // namespace upanel
