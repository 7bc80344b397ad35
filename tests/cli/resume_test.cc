// `upanel run --checkpoint-every N` and `upanel run --resume OUT`, end to end on the built binary:
// a run killed with SIGKILL at a seeded random step leaves a history.csv that parses with a
// complete last row and a summary.json that says "running"; resumed, its history.csv (and the
// other tables) is byte for byte the one of a run that was never stopped, with the same threads,
// for a 3-D rollup case, a rotor and a 2-D case. A finished run, a changed case and a checkpoint
// of another version are refused with their messages, and nothing in the folder changes.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "solver/checkpoint/fnv1a64.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

// The completed rows of a table: lines that start with a digit.
int Rows(const fs::path& table) {
  int n = 0;
  for (const std::string& l : Lines(ReadFile(table))) n += !l.empty() && l[0] >= '0' && l[0] <= '9';
  return n;
}

// Starts `upanel ARGS...` (output to /dev/null), waits until history.csv in `out` has at least
// `rows` rows and kills the process with SIGKILL. Returns the rows it had then; -1 when the run
// ended by itself first (a test that could not kill it).
int RunAndKill(const std::vector<std::string>& args, const fs::path& out, int rows) {
  const std::string binary = UpanelBinary();
  std::vector<std::string> all = {binary};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  const fs::path history = out / "history.csv";
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < give_up) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return -1;
    if (fs::exists(history) && Rows(history) >= rows) break;
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFSIGNALED(status)) return -1;
  return Rows(history);
}

// What a killed run leaves: a history whose every line is complete, rows 1..n in order with the
// header's column count, a summary that says the run is still running, and a checkpoint.
void ExpectValidPartialRun(const fs::path& out, int steps) {
  const std::string text = ReadFile(out / "history.csv");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is cut";
  const std::vector<std::string> lines = CsvLines(out / "history.csv");
  ASSERT_GE(lines.size(), 2u);
  const size_t columns = Split(lines[0]).size();
  for (size_t i = 1; i < lines.size(); ++i) {
    EXPECT_EQ(Split(lines[i]).size(), columns) << lines[i];
    EXPECT_EQ(Split(lines[i])[0], std::to_string(i));
  }
  EXPECT_LT(static_cast<int>(lines.size()) - 1, steps);
  EXPECT_EQ(JsonValue(ReadFile(out / "summary.json"), "termination"), "\"running\"");
  EXPECT_TRUE(fs::exists(out / "checkpoint"));
}

// A kill step drawn at random, but the same on every run of the test.
int KillStep(int lo, int hi, unsigned seed) {
  std::mt19937 random(seed);
  return std::uniform_int_distribution<int>(lo, hi)(random);
}

struct ResumeCase {
  const char* name;
  const char* file;
  std::vector<std::string> settings;  // --set, for reference and killed run alike
  int steps;
  int kill_lo, kill_hi;
  std::vector<const char*> tables;    // compared byte for byte besides history.csv
};

void PrintTo(const ResumeCase& c, std::ostream* os) { *os << c.name; }

class ResumeTest : public ::testing::TestWithParam<ResumeCase> {};

TEST_P(ResumeTest, KilledAndResumedGivesTheUnbrokenHistory) {
  const ResumeCase& p = GetParam();
  ScratchDir scratch;
  const fs::path whole = scratch / "whole", broken = scratch / "broken";
  std::vector<std::string> common = {"--threads", "2", "--quiet"};
  for (const std::string& s : p.settings) {
    common.push_back("--set");
    common.push_back(s);
  }
  // The reference writes no checkpoints: checkpointing must not touch the numbers either.
  std::vector<std::string> args = {"run", CaseData(p.file), "--out", whole.string()};
  args.insert(args.end(), common.begin(), common.end());
  const CommandResult r = RunUpanel(args, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(whole / "checkpoint"));

  const int kill_at = KillStep(p.kill_lo, p.kill_hi, 12);
  args = {"run", CaseData(p.file), "--out", broken.string(), "--checkpoint-every", "1"};
  args.insert(args.end(), common.begin(), common.end());
  const int rows = RunAndKill(args, broken, kill_at);
  ASSERT_GT(rows, 0) << "the run ended before it could be killed at step " << kill_at;
  ExpectValidPartialRun(broken, p.steps);

  const CommandResult resumed =
      RunUpanel({"run", "--resume", broken.string(), "--threads", "2"}, scratch);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("upanel: resumed from the checkpoint after step "), std::string::npos);
  EXPECT_EQ(ReadFile(broken / "history.csv"), ReadFile(whole / "history.csv"))
      << "killed after " << rows << " rows";
  for (const char* table : p.tables) {
    EXPECT_EQ(ReadFile(broken / table), ReadFile(whole / table)) << table;
  }
  // Every flow-field file (a line's CSV and its .vti), byte for byte.
  if (fs::exists(whole / "vtk" / "fields")) {
    int files = 0;
    for (const auto& e : fs::directory_iterator(whole / "vtk" / "fields")) {
      EXPECT_EQ(ReadFile(broken / "vtk" / "fields" / e.path().filename()), ReadFile(e.path()))
          << e.path().filename() << ", killed after " << rows << " rows";
      ++files;
    }
    EXPECT_GT(files, 0);
  }
  const std::string summary = ReadFile(broken / "summary.json");
  EXPECT_EQ(JsonValue(summary, "termination"), "\"completed\"");
  EXPECT_EQ(JsonValue(summary, "steps"), std::to_string(p.steps));
  const int from = std::atoi(JsonValue(summary, "resumed_from_step").c_str());
  EXPECT_GE(from, 1);
  EXPECT_LE(from, rows);
  EXPECT_EQ(JsonValue(summary, "files"), JsonValue(ReadFile(whole / "summary.json"), "files"));
  // Ended: the checkpoint is gone with every temporary file.
  for (const auto& e : fs::directory_iterator(broken)) {
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
    EXPECT_NE(e.path().filename(), "checkpoint");
  }

  // Once more: the run has ended, so it is refused and nothing changes.
  const auto before = FolderContents(broken);
  const CommandResult again = RunUpanel({"run", "--resume", broken.string()}, scratch);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err, broken.string() + ": the run has already ended (summary.json: completed "
                                          "after " + std::to_string(p.steps) + " of " +
                           std::to_string(p.steps) +
                           " steps); there is nothing to resume, and nothing was changed\n");
  EXPECT_EQ(FolderContents(broken), before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ResumeTest,
    ::testing::Values(
        // A free wake that rolls up, two components, section loads every 5 steps.
        // Probes fixed in the inertial frame: their dphi/dt continues from probes.csv. A field
        // line every other step, so that one is due within three steps of any resume: its
        // dphi/dt continues from the potential history in the checkpoint.
        ResumeCase{"Wing", "coarse_wing.yaml",
                   {"simulation.steps=30",
                    "outputs.probes={frame: inertial, points: [[-2, 0, 0.3], [0.5, 1, -0.2]]}",
                    "outputs.fields=[{name: cut, line: {from: [1.5, -1, 0.1], to: [1.5, 1, 0.1], "
                    "points: 7}}]",
                    "outputs.fields_every=2"},
                   30, 3, 25,
                   {"sections_history.csv", "sections.csv", "chordwise.csv", "probes.csv",
                    "vtk/run_fields.pvd"}},
        // A rotor: its own frame, the far-wake cylinder's relaxed strength in the state; a probe
        // of the inflow under the hub, fixed in the body.
        ResumeCase{"Rotor", "coarse_rotor_hover.yaml", {"outputs.probes=[[0, 0.3, -0.1]]"}, 36, 3, 30,
                   {"probes.csv"}},
        // A thin delta shedding from its leading edges: each side's Cp (spanwise.csv) takes the
        // rate of the sheets' mean potential, whose history is in the checkpoint.
        ResumeCase{"DeltaSheets", "delta_ar1_leading_edge.yaml",
                   {"simulation.steps=40", "outputs.spanwise_stations=[0.5, 0.8]"}, 40, 3, 30,
                   {"spanwise.csv"}},
        // A wing-body whose flat base sheds into its open region: the rim's Kutta offsets follow
        // the onset at each step (nothing of them in the checkpoint), the base panels no source.
        ResumeCase{"ShedBase", "wing_body.yaml",
                   {"simulation.steps=30", "geometry.0.fuselage.base={shape: flat, shed: true}"},
                   30, 3, 25, {}},
        // 2-D: a long enough run (the wake's cost grows with its length) to be caught mid-way.
        ResumeCase{"TwoD", "coarse_2d.yaml", {"simulation.steps=800"}, 800, 20, 400,
                   {"chordwise.csv", "wake_vortices.csv"}}),
    [](const ::testing::TestParamInfo<ResumeCase>& info) { return std::string(info.param.name); });

// A coarse wing run killed after its third row, for the refusals.
fs::path KilledWing(const ScratchDir& scratch) {
  const fs::path out = scratch / "out";
  const int rows = RunAndKill({"run", CaseData("coarse_wing.yaml"), "--out", out.string(),
                               "--set", "simulation.steps=40", "--checkpoint-every", "1",
                               "--threads", "1", "--quiet"},
                              out, 3);
  EXPECT_GT(rows, 0) << "the run ended before it could be killed";
  return out;
}

TEST(Resume, RefusesACaseChangedAfterTheRunStarted) {
  ScratchDir scratch;
  const fs::path out = KilledWing(scratch);
  const std::string text = ReadFile(out / "case.yaml");
  const std::string edited =
      text.substr(0, text.find("steps: 40")) + "steps: 50" + text.substr(text.find("steps: 40") + 9);
  ASSERT_NE(edited, text);
  WriteFile(out / "case.yaml", edited);
  const auto before = FolderContents(out);
  const CommandResult r = RunUpanel({"run", "--resume", out.string()}, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, (out / "checkpoint").string() + ": written for case hash " +
                       Fnv1a64::ToHex(Fnv1a64::Of(text)) + " by upanel " + UPANEL_VERSION + "; " +
                       (out / "case.yaml").string() + " now hashes to " +
                       Fnv1a64::ToHex(Fnv1a64::Of(edited)) +
                       ": the case was changed after the run started, so the checkpoint does not "
                       "continue it\n");
  EXPECT_EQ(FolderContents(out), before);
}

TEST(Resume, RefusesACheckpointOfAnotherVersion) {
  ScratchDir scratch;
  const fs::path out = KilledWing(scratch);
  const std::string text = ReadFile(out / "checkpoint");
  const std::string line = std::string("upanel_version ") + UPANEL_VERSION + "\n";
  ASSERT_NE(text.find(line), std::string::npos);
  WriteFile(out / "checkpoint", text.substr(0, text.find(line)) + "upanel_version 0.0.1\n" +
                                    text.substr(text.find(line) + line.size()));
  const auto before = FolderContents(out);
  const CommandResult r = RunUpanel({"run", "--resume", out.string()}, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, (out / "checkpoint").string() + ": written by upanel 0.0.1; this is upanel " +
                       UPANEL_VERSION +
                       ", which resumes only its own checkpoints (a step of another version need "
                       "not give the same bits)\n");
  EXPECT_EQ(FolderContents(out), before);
}

TEST(Resume, RefusesAHistoryChangedSinceTheCheckpoint) {
  ScratchDir scratch;
  const fs::path out = KilledWing(scratch);
  std::string history = ReadFile(out / "history.csv");
  history[history.find("\n1,") + 1] = '7';  // step 1's row edited
  WriteFile(out / "history.csv", history);
  const auto before = FolderContents(out);
  const CommandResult r = RunUpanel({"run", "--resume", out.string()}, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((out / "history.csv").string() + ": its first "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("; it was changed since the checkpoint"), std::string::npos) << r.err;
  EXPECT_EQ(FolderContents(out), before);
}

TEST(Resume, RefusesAFolderWithoutACheckpoint) {
  ScratchDir scratch;
  const CommandResult r = RunUpanel({"run", "--resume", (scratch / "none").string()}, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, (scratch / "none").string() + ": no such folder; nothing to resume\n");
}

TEST(Resume, UsageIsCaseAndOutOrResumeAlone) {
  ScratchDir scratch;
  const std::string out = (scratch / "o").string();
  EXPECT_EQ(RunUpanel({"run", CaseData("coarse_wing.yaml"), "--resume", out}, scratch).exit_code, 2);
  EXPECT_EQ(RunUpanel({"run", "--resume", out, "--set", "simulation.steps=3"}, scratch).exit_code, 2);
  EXPECT_EQ(RunUpanel({"run", "--out", out}, scratch).exit_code, 2);
  EXPECT_EQ(RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out, "--checkpoint-every",
                       "-1"},
                      scratch)
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(out));
  if (RunUpanel({"run", "--help"}, scratch).out.find("--images") != std::string::npos) {
    const CommandResult vtk = RunUpanel({"run", "--resume", out, "--vtk"}, scratch);
    EXPECT_EQ(vtk.exit_code, 2);
    EXPECT_NE(vtk.err.find("--vtk/--images cannot be resumed"), std::string::npos) << vtk.err;
  }
}

TEST(Resume, TheCaseKeyIsValidatedWithItsName) {
  ScratchDir scratch;
  const fs::path out = scratch / "o";
  const CommandResult r = RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out.string(),
                                     "--set", "simulation.checkpoint_every=-2"},
                                    scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "--set simulation.checkpoint_every=-2: simulation.checkpoint_every: expected an "
            "integer >= 0 (steps between checkpoints; 0: none), got -2\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Resume, TheResolvedCaseCarriesTheCheckpointCadence) {
  ScratchDir scratch;
  const fs::path out = scratch / "o";
  ASSERT_EQ(RunUpanel({"run", CaseData("coarse_2d.yaml"), "--out", out.string(),
                       "--checkpoint-every", "7", "--quiet"},
                      scratch)
                .exit_code,
            0);
  EXPECT_NE(ReadFile(out / "case.yaml").find("checkpoint_every: 7"), std::string::npos);
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_EQ(JsonValue(summary, "written"), "2");  // after steps 7 and 14 of 20
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
}

}  // namespace
}  // namespace upanel
