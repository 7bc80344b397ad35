// The checkpoint's text format (solver/checkpoint): FNV-1a 64 against its published test values,
// doubles that come back to the bit, a SimulationState and a Simulation2DState read back from
// their text continuing the run as the one that never stopped, and the messages a damaged or
// foreign checkpoint gets.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "solver/checkpoint/checkpoint_error.h"
#include "solver/checkpoint/checkpoint_text_reader.h"
#include "solver/checkpoint/checkpoint_text_writer.h"
#include "solver/checkpoint/fnv1a64.h"
#include "solver/checkpoint/run_checkpoint.h"
#include "solver/checkpoint/simulation_2d_state_io.h"
#include "solver/checkpoint/simulation_state_io.h"
#include "solver/simulation/simulation.h"
#include "support/rectangular_wing.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "no CheckpointError";
}

TEST(Fnv1a64, GivesThePublishedValues) {
  // From the FNV reference test suite (Noll, "FNV hash" test vectors).
  EXPECT_EQ(Fnv1a64::ToHex(Fnv1a64::Of("")), "cbf29ce484222325");
  EXPECT_EQ(Fnv1a64::ToHex(Fnv1a64::Of("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(Fnv1a64::ToHex(Fnv1a64::Of("foobar")), "85944171f73967e8");
  Fnv1a64 pieces;  // fed in pieces, the same hash
  pieces.Update("foo");
  pieces.Update("bar");
  EXPECT_EQ(pieces.value(), Fnv1a64::Of("foobar"));
}

TEST(CheckpointText, RealsComeBackToTheBit) {
  const std::vector<double> values = {0.1,
                                      -0.0,
                                      1.0 / 3.0,
                                      kPi,
                                      -2.5e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::infinity()};
  CheckpointTextWriter out;
  out.Reals("values", values);
  out.Key("text").Text("a \"quoted\" line\\ and\na second");
  CheckpointTextReader in(out.text(), "mem");
  const std::vector<double> back = in.Reals("values");
  ASSERT_EQ(back.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[i]), std::bit_cast<std::uint64_t>(values[i]))
        << values[i];
  }
  EXPECT_EQ(in.Key("text").Text(), "a \"quoted\" line\\ and\na second");
  in.End();
  EXPECT_TRUE(in.AtEnd());
  EXPECT_EQ(out.text().substr(0, 29), "values 8 0x1.999999999999ap-4");
}

TEST(CheckpointText, NamesTheLineAndWhatItExpected) {
  EXPECT_EQ(Message([] {
              CheckpointTextReader in("step 3\nmu 2 0x1p+0\n", "OUT/checkpoint");
              in.Key("step").Int();
              in.Reals("mu");
            }),
            "OUT/checkpoint:2: expected a hexadecimal real (0x1.8p+1) after `mu`, got `mu 2 "
            "0x1p+0` (too few values)");
  EXPECT_EQ(Message([] {
              CheckpointTextReader in("step 3 4\n", "OUT/checkpoint");
              in.Key("step").Int();
              in.End();
            }),
            "OUT/checkpoint:1: expected no more values after `step`, got `step 3 4` (too many "
            "values)");
  EXPECT_EQ(Message([] {
              CheckpointTextReader in("step 3\n", "OUT/checkpoint");
              in.Key("step").Int();
              in.Key("time_step");
            }),
            "OUT/checkpoint:2: expected `time_step`, got the end of the file (it is cut short)");
  EXPECT_EQ(Message([] {
              CheckpointTextReader in("time_step 0.25\n", "OUT/checkpoint");
              in.Key("time_step").Real();
            }),
            "OUT/checkpoint:1: expected a hexadecimal real (0x1.8p+1) in `time_step`, got "
            "`0.25`");
}

Motion PitchAndHeave() {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 4.0 * kDeg;
  mo.pivot_body = Vec3(0.25, 0.0, 0.0);
  mo.pitch_amplitude = 3.0 * kDeg;
  mo.pitch_omega = 8.0;
  mo.heave_amplitude = 0.05;
  mo.heave_omega = 6.0;
  return Motion(mo);
}

TEST(SimulationStateText, ContinuesTheRunToTheBit) {
  SimulationOptions so;
  so.wake.max_rows = 6;
  Simulation whole(testing::RectangularWing(4.0, 4, 3, 30), PitchAndHeave(), so);
  std::vector<StepResult> reference;
  for (int i = 0; i < 12; ++i) reference.push_back(whole.Step());

  Simulation first(testing::RectangularWing(4.0, 4, 3, 30), PitchAndHeave(), so);
  for (int i = 0; i < 7; ++i) first.Step();
  CheckpointTextWriter out;
  WriteSimulationState(first.State(), &out);
  const std::string text = out.text();
  CheckpointTextReader in(text, "mem");
  const SimulationState back = ReadSimulationState(&in);
  EXPECT_TRUE(in.AtEnd());
  CheckpointTextWriter again;
  WriteSimulationState(back, &again);
  EXPECT_EQ(again.text(), text);  // hex reals: the same text is the same bits

  Simulation second(testing::RectangularWing(4.0, 4, 3, 30), PitchAndHeave(), so, back);
  for (int i = 7; i < 12; ++i) {
    const StepResult r = second.Step();
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.total.CL, reference[i].total.CL) << "step " << r.step;
    EXPECT_EQ(r.total.Cm, reference[i].total.Cm) << "step " << r.step;
    EXPECT_EQ(r.linear_residual, reference[i].linear_residual) << "step " << r.step;
  }
}

TEST(Simulation2DStateText, ContinuesTheRunToTheBit) {
  two_d::Motion2DOptions m;
  m.alpha0 = 2 * kDeg;
  m.pitch_amplitude = 4 * kDeg;
  m.pitch_omega = 1.5;
  two_d::Simulation2DOptions o;
  const Airfoil a = Airfoil::Naca4("0012", 40);
  two_d::Simulation2D whole(a, m, o);
  std::vector<two_d::Step2DResult> reference;
  for (int k = 0; k < 30; ++k) reference.push_back(whole.Step());
  two_d::Simulation2D first(a, m, o);
  for (int k = 0; k < 20; ++k) first.Step();
  CheckpointTextWriter out;
  WriteSimulation2DState(first.Checkpoint(), &out);
  CheckpointTextReader in(out.text(), "mem");
  two_d::Simulation2D second(a, m, o);
  second.Restore(ReadSimulation2DState(&in));
  for (int k = 20; k < 30; ++k) {
    const two_d::Step2DResult r = second.Step();
    EXPECT_EQ(r.cl, reference[k].cl) << "step " << r.step;
    EXPECT_EQ(r.cp, reference[k].cp) << "step " << r.step;
  }
  EXPECT_EQ(second.WakeVortices(), whole.WakeVortices());
}

RunCheckpoint SmallCheckpoint() {
  two_d::Simulation2D sim(Airfoil::Naca4("0012", 20), two_d::Motion2DOptions(),
                          two_d::Simulation2DOptions());
  for (int k = 0; k < 3; ++k) sim.Step();
  RunCheckpoint c;
  c.header.upanel_version = UPANEL_VERSION;
  c.header.case_hash = Fnv1a64::ToHex(Fnv1a64::Of("case"));
  c.header.two_d = true;
  c.header.threads = 2;
  c.steps = 3;
  c.max_linear_residual = 1e-15;
  c.streams.push_back({"history.csv", StreamMark{120, 42}});
  c.state = sim.Checkpoint();
  return c;
}

TEST(RunCheckpointText, ReadsBackWhatWasWritten) {
  const std::string text = RunCheckpointText(SmallCheckpoint());
  EXPECT_EQ(text.substr(0, text.find("run.steps")),
            std::string("upanel-checkpoint 2\nupanel_version ") + UPANEL_VERSION +
                "\ncase_hash " + Fnv1a64::ToHex(Fnv1a64::Of("case")) + "\nmode 2d\nthreads 2\n");
  const RunCheckpoint c = ReadRunCheckpoint(text, "OUT/checkpoint");
  EXPECT_EQ(c.steps, 3);
  EXPECT_EQ(c.max_linear_residual, 1e-15);
  ASSERT_EQ(c.streams.size(), 1u);
  EXPECT_EQ(c.streams[0].first, "history.csv");
  EXPECT_EQ(c.streams[0].second.bytes, 120u);
  EXPECT_EQ(c.streams[0].second.hash, 42u);
  EXPECT_EQ(RunCheckpointText(c), text);
}

TEST(RunCheckpointText, RefusesADamagedOrForeignFile) {
  const std::string text = RunCheckpointText(SmallCheckpoint());
  // One digit changed in the body: the end line's hash no longer matches.
  std::string damaged = text;
  damaged[damaged.find("run.max_linear_residual 0x1.") + 28] ^= 1;
  EXPECT_NE(Message([&] { ReadRunCheckpoint(damaged, "OUT/checkpoint"); })
                .find("OUT/checkpoint: its text hashes to "),
            std::string::npos);
  // Cut short (a copy that stopped half way; the run itself renames only complete files).
  EXPECT_NE(Message([&] { ReadRunCheckpoint(text.substr(0, text.size() / 2), "OUT/checkpoint"); })
                .find("OUT/checkpoint:"),
            std::string::npos);
  EXPECT_EQ(Message([] { ReadRunCheckpointHeader("history\n", "OUT/checkpoint"); }),
            "OUT/checkpoint:1: expected `upanel-checkpoint`, got `history`");
  EXPECT_EQ(Message([] {
              ReadRunCheckpointHeader("upanel-checkpoint 7\nupanel_version 9.0.0\n", "OUT/checkpoint");
            }),
            std::string("OUT/checkpoint: checkpoint format 7 (written by upanel 9.0.0); upanel ") +
                UPANEL_VERSION + " reads format 2");
}

}  // namespace
}  // namespace upanel
