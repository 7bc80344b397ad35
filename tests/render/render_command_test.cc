// `upanel render DIR` on a run folder (history.csv, chordwise.csv and the VTK series written by
// the run's observers): the figures and their index page come out, and a missing history is an
// error. Also `upanel run --vtk --images`'s observers and their report.
#include <cmath>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/image.h"
#include "render/vtk_export.h"
#include "tests/render/render_test_support.h"
#include "tools/cli/render_command.h"

namespace upanel {
namespace {

namespace fs = std::filesystem;

// A case file the solver's loader accepts (render reads a run's case.yaml with LoadCase), with
// `outputs` appended.
std::string TinyWingCase(const std::string& outputs = "") {
  return "name: tiny_wing\n"
         "geometry:\n"
         "  - wing: {airfoil: naca0012, span: 4, root_chord: 1, chordwise_panels: 4, spanwise_panels: 2}\n"
         "motion: {speed: 10, alpha_deg: 8}\n"
         "simulation: {steps: 4}\n" +
         outputs;
}

// A run folder as `upanel run --vtk --images` leaves it, from a tiny wing run.
fs::path MakeRunFolder(const std::string& name, std::vector<std::string>* report,
                       Mesh mesh = render::testing::CoarseWing(4, 2)) {
  const fs::path dir = render::testing::FreshDirectory(name);
  RenderRunOptions o;
  o.out_dir = dir.string();
  o.vtk = true;
  o.images = true;
  o.every = 2;
  o.width = 320;
  o.height = 240;
  o.case_name = name;
  const RunObservers observers = MakeRunObservers(o);
  std::vector<SimulationObserver*> raw = observers.List();
  EXPECT_EQ(raw.size(), 2u);
  render::testing::SnapshotRecorder recorder;
  raw.push_back(&recorder);
  render::testing::RunWing(std::move(mesh), 4, raw, 8.0);
  bool ok = false;
  *report = FinishRunObservers(observers, &ok);
  EXPECT_TRUE(ok);

  std::ofstream h(dir / "history.csv");
  h << "# history\nstep,time_s,Vt_over_c,alpha_deg,CL_wind,CD_wind,Cm_pitch\n";
  for (const SimulationSnapshot& s : recorder.snapshots)
    h << s.step << ',' << s.time << ',' << 10.0 * s.time << ",8," << s.coefficients.CL << ','
      << s.coefficients.CD << ',' << s.coefficients.Cm << '\n';
  std::ofstream c(dir / "chordwise.csv");
  c << "step,time_s,component,station_m,strip_station_m,surface,x_over_c,cp\n"
    << "4,0.1,0,0.5,0.5,upper,0.1,-1.2\n4,0.1,0,0.5,0.5,upper,0.5,-0.4\n"
    << "4,0.1,0,0.5,0.5,lower,0.1,0.3\n4,0.1,0,0.5,0.5,lower,0.5,0.1\n";
  std::ofstream(dir / "case.yaml") << TinyWingCase();
  return dir;
}

TEST(RenderCommand, RunObserversWriteTheSeriesAndTheFrames) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_run_observers", &report);
  EXPECT_TRUE(fs::is_regular_file(dir / "vtk" / "run.pvd"));
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000002.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000004.png"));
  ASSERT_EQ(report.size(), 2u);
  EXPECT_NE(report[0].find("vtk: 2 steps"), std::string::npos) << report[0];
  EXPECT_NE(report[1].find("images: 2 frames"), std::string::npos) << report[1];
  EXPECT_NE(report[1].find("movie"), std::string::npos) << report[1];
}

TEST(RenderCommand, MakesTheFiguresAndTheirIndexFromARunFolder) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command", &report);
  std::ofstream(dir / "reference.csv") << "# label: made-up reference\nVt_over_c,CL_wind\n1,0.3\n2,0.4\n";
  RenderCommandOptions o;
  o.run_dir = dir.string();
  o.size = "480x360";
  o.view = "top";
  o.references = {(dir / "reference.csv").string()};
  ASSERT_EQ(RenderCommand(o), 0);
  const fs::path figures = dir / "figures";
  for (const char* f : {"history_CL_wind.png", "history_CD_wind.png", "history_Cm_pitch.png",
                        "chordwise_cp_0.png", "cp_top.png", "index.html"})
    EXPECT_TRUE(fs::is_regular_file(figures / f)) << f;
  EXPECT_FALSE(fs::exists(figures / "hysteresis_CL_wind.png"));  // alpha does not vary
  render::RgbImage image;
  std::string error;
  ASSERT_TRUE(render::ReadPng((figures / "cp_top.png").string(), &image, &error)) << error;
  EXPECT_EQ(image.width, 480);
  EXPECT_EQ(image.height, 360);
  std::ifstream in(figures / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("tiny_wing: CL_wind against Vt_over_c"), std::string::npos);
  EXPECT_NE(html.str().find("cp_top.png"), std::string::npos);
}

TEST(RenderCommand, DrawsARotorsThrustTorqueAndFigureOfMeritAgainstRevolutions) {
  // A rotor's history (columns as upanel run writes them, values made up): one chart each of
  // CT (the rotor's with its blades'), CQ and FM, against revolutions.
  const fs::path dir = render::testing::FreshDirectory("render_rotor");
  std::ofstream h(dir / "history.csv");
  h << "step,time_s,Vt_over_c,CL_wind,revolutions,CT[main],CQ[main],CP[main],FM[main],"
       "CT[main.blade1],CT[main.blade2]\n";
  for (int i = 1; i <= 6; ++i) {
    const double ct = 0.004 + 0.002 / i, cq = 0.0004 + 0.0001 / i;
    h << i << ',' << 0.001 * i << ',' << 0.1 * i << ",0," << i / 6.0 << ',' << ct << ',' << cq << ','
      << cq << ',' << std::pow(ct, 1.5) / (std::sqrt(2.0) * cq) << ',' << ct / 2 << ',' << ct / 2 << '\n';
  }
  h.close();
  std::ofstream(dir / "case.yaml") << TinyWingCase();
  RenderCommandOptions o;
  o.run_dir = dir.string();
  o.size = "320x240";
  ASSERT_EQ(RenderCommand(o), 0);
  for (const char* f : {"history_CT_main.png", "history_CQ_main.png", "history_FM_main.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / "figures" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "figures" / "history_CT_main.blade1.png"));  // blades go on CT's chart
  std::ifstream in(dir / "figures" / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("CT[main] against revolutions"), std::string::npos);
}

TEST(RenderCommand, DrawsRotorBladesAgainstRadiusWithAReferenceAtEachStation) {
  // A rotor run's tables as upanel run writes them (values made up) and a reference of -Cp at
  // radial stations: the spanwise chart against r/R and one chordwise chart per station.
  const fs::path dir = render::testing::FreshDirectory("render_rotor_stations");
  std::ofstream(dir / "history.csv") << "step,time_s,Vt_over_c,CL_wind\n1,0.001,0.1,0\n2,0.002,0.2,0\n";
  std::ofstream(dir / "sections.csv")
      << "step,time_s,component,span_station_m,cl,r_over_R\n"
         "2,0.002,main.blade1,0.6,0.3,0.5\n2,0.002,main.blade1,1.08,0.35,0.9\n";
  std::ofstream(dir / "rotor_chordwise.csv")
      << "step,time_s,component,r_over_R,surface,x_over_c,cp_local\n"
         "2,0.002,main.blade1,0.5,lower,0.5,0.1\n2,0.002,main.blade1,0.5,upper,0.5,-0.7\n"
         "2,0.002,main.blade1,0.9,lower,0.5,0.1\n2,0.002,main.blade1,0.9,upper,0.5,-0.6\n";
  std::ofstream(dir / "table17.csv") << "# label: Table 17\nr_over_R,surface,x_over_c,minus_Cp\n"
                                        "0.5,upper,0.4,0.75\n0.9,upper,0.4,0.65\n";
  std::ofstream(dir / "cl.csv") << "# label: measured cl\nr_over_R,cl\n0.5,0.29\n";
  std::ofstream(dir / "case.yaml") << TinyWingCase();
  RenderCommandOptions o;
  o.run_dir = dir.string();
  o.size = "320x240";
  o.references = {(dir / "table17.csv").string(), (dir / "cl.csv").string()};
  ASSERT_EQ(RenderCommand(o), 0);
  for (const char* f : {"spanwise_cl_r_over_R.png", "rotor_chordwise_cp_0.png", "rotor_chordwise_cp_1.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / "figures" / f)) << f;
  std::ifstream in(dir / "figures" / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("chordwise pressure at r/R 0.9"), std::string::npos);
}

TEST(RenderCommand, PlotsEachFitWithItsDataAndGathersAGalleryPage) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command_fit", &report);
  {
    // A fit table as `upanel fit` writes it: data and fitted curve, y = sin t.
    std::ofstream f(dir / "fit_pitch-damping.csv");
    f << "run,time_s,alpha_deg,Cm,Cm_fit\n";
    for (int i = 0; i <= 200; ++i) {
      const double t = 0.05 * i;
      f << "0," << t << ",0," << std::sin(t) + 0.01 << ',' << std::sin(t) << '\n';
    }
  }
  RenderCommandOptions o;
  o.run_dir = dir.string();
  ASSERT_EQ(RenderCommand(o), 0);
  const fs::path png = dir / "figures" / "fit_pitch-damping_Cm.png";
  render::RgbImage image;
  std::string error;
  ASSERT_TRUE(render::ReadPng(png.string(), &image, &error)) << error;
  EXPECT_EQ(image.width, 1000);
  EXPECT_EQ(image.height, 700);
  // The manifest lists it, and `upanel index` gathers it into one page.
  IndexCommandOptions index;
  index.out_dir = (dir / "page").string();
  index.run_dirs = {dir.string()};
  ASSERT_EQ(IndexCommand(index), 0);
  std::ifstream in(dir / "page" / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("pitch-damping fit of Cm"), std::string::npos);
  EXPECT_NE(html.str().find("fit_pitch-damping_Cm.png"), std::string::npos);
  EXPECT_NE(html.str().find("history_CL_wind.png"), std::string::npos);
  // A folder that was never rendered is an error naming it.
  index.run_dirs = {(dir / "nowhere").string()};
  EXPECT_EQ(IndexCommand(index), 1);
}

TEST(RenderCommand, TakesTheViewAndSizeFromTheRunsCaseUnlessTold) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command_case_view", &report);
  std::ofstream(dir / "case.yaml")
      << TinyWingCase("outputs:\n  view: top\n  camera: []\n  image_size: [400, 300]\n");
  RenderCommandOptions o;
  o.run_dir = dir.string();
  ASSERT_EQ(RenderCommand(o), 0);
  render::RgbImage image;
  std::string error;
  ASSERT_TRUE(render::ReadPng((dir / "figures" / "cp_top.png").string(), &image, &error)) << error;
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 300);
  o.view = "side";
  o.size = "320x240";
  ASSERT_EQ(RenderCommand(o), 0);
  ASSERT_TRUE(render::ReadPng((dir / "figures" / "cp_side.png").string(), &image, &error)) << error;
  EXPECT_EQ(image.width, 320);
}

TEST(RenderCommand, ColoursTheBodyByTheTranspirationVelocityWhenAsked) {
  // Every panel of the wing blows or sucks with v_N = 3 n_z m/s: out of the upper surface, into
  // the lower one. The run's VTK files carry it, and the top view coloured by vn shows the upper
  // surface red (the map's outflow end) all over.
  Mesh mesh = render::testing::CoarseWing(4, 2);
  const std::vector<Panel> panels = BuildPanels(mesh, mesh.nodes_body);
  for (const Panel& p : panels) mesh.transpiration.push_back(3.0 * p.normal.z());
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command_vn", &report, mesh);
  std::ofstream(dir / "case.yaml") << TinyWingCase("outputs:\n  image_size: [400, 300]\n");

  // The series carries v_N to the file's precision.
  std::vector<render::PvdEntry> steps;
  std::string error;
  ASSERT_TRUE(render::ReadPvdCollection((dir / "vtk" / "run_surface.pvd").string(), &steps, &error))
      << error;
  SimulationSnapshot back;
  ASSERT_TRUE(render::ReadVtkStep((dir / "vtk" / steps.back().file).string(), "", &back, &error))
      << error;
  ASSERT_EQ(back.transpiration.size(), mesh.transpiration.size());
  for (std::size_t i = 0; i < back.transpiration.size(); ++i)
    EXPECT_NEAR(back.transpiration[i], mesh.transpiration[i], 1e-12) << "panel " << i;

  RenderCommandOptions o;
  o.run_dir = dir.string();
  o.colour_by = "vn";
  for (const std::string view : {"top", "side"}) {
    o.view = view;
    ASSERT_EQ(RenderCommand(o), 0) << view;
  }
  EXPECT_FALSE(fs::exists(dir / "figures" / "cp_top.png"));  // the vn views have their own names
  render::RgbImage top;
  ASSERT_TRUE(render::ReadPng((dir / "figures" / "vn_top.png").string(), &top, &error)) << error;
  ASSERT_TRUE(fs::is_regular_file(dir / "figures" / "vn_side.png"));
  // Between the two scalar bars (each holds both ends of its map): many strongly red pixels
  // (the upper surface, v_N near +3) and next to no strongly blue ones (v_N < 0 is underneath).
  const auto count = [](const render::RgbImage& image, int sign) {
    int n = 0;
    for (int y = 30; y < 290; ++y)
      for (int x = 60; x < 340; ++x) {
        const render::Rgb c = image.At(x, y);
        n += sign * (int(c[0]) - int(c[2])) > 80;
      }
    return n;
  };
  const int red = count(top, +1), blue = count(top, -1);
  EXPECT_GT(red, 3000);
  EXPECT_LT(blue, red / 20) << red << " red pixels";
  const std::string manifest = [&] {
    std::ifstream in(dir / "figures" / "figures.tsv");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  EXPECT_NE(manifest.find("coloured by the transpiration velocity v_N (outward, m/s)"),
            std::string::npos)
      << manifest;
  // Rendered view by view, the folder's manifest lists every view still there.
  EXPECT_NE(manifest.find("vn_top.png\t"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("vn_side.png\t"), std::string::npos) << manifest;
  // The same step coloured by Cp is another picture: red only along the leading edge.
  o.colour_by = "cp";
  o.view = "top";
  ASSERT_EQ(RenderCommand(o), 0);
  render::RgbImage cp;
  ASSERT_TRUE(render::ReadPng((dir / "figures" / "cp_top.png").string(), &cp, &error)) << error;
  EXPECT_LT(count(cp, +1), red / 2);
  std::ifstream in(dir / "figures" / "figures.tsv");
  std::stringstream all;
  all << in.rdbuf();
  for (const char* file : {"cp_top.png\t", "vn_top.png\t", "vn_side.png\t", "history_CL_wind.png\t"}) {
    const std::size_t first = all.str().find(file);
    EXPECT_NE(first, std::string::npos) << file << "\n" << all.str();
    EXPECT_EQ(all.str().find(file, first + 1), std::string::npos) << file << " twice";
  }
}

TEST(RenderCommand, ColouringByAQuantityTheRunDidNotWriteIsAnError) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command_no_vn", &report);
  RenderCommandOptions o;
  o.run_dir = dir.string();
  o.colour_by = "vn";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RenderCommand(o), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("upanel render: scene: the snapshot has no transpiration_m_s for every "
                     "panel, so it cannot be coloured by vn (the case has no transpiration "
                     "patches)"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "figures" / "vn_iso.png"));
  o.colour_by = "cp_upper";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RenderCommand(o), 1);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find(
                "cannot be coloured by cp_upper (each side's Cp is written only for meshes with "
                "thin sheets)"),
            std::string::npos);
}

// --inset: the lift history again, with the last step's 3-D view set into its top-left corner
// (render/chart_inset.h tests the placement): a picture of the chart's size that differs from
// the plain chart there, listed on the page; without the VTK series
// it is an error that says what --inset needs.
TEST(RenderCommand, InsetsTheLastViewIntoTheLiftHistory) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command_inset", &report);
  RenderCommandOptions o;
  o.run_dir = dir.string();
  o.size = "480x360";
  o.view = "top";
  o.inset = true;
  ASSERT_EQ(RenderCommand(o), 0);
  const fs::path figures = dir / "figures";
  render::RgbImage plain, inset;
  std::string error;
  ASSERT_TRUE(render::ReadPng((figures / "history_CL_wind.png").string(), &plain, &error)) << error;
  ASSERT_TRUE(render::ReadPng((figures / "history_CL_wind_inset.png").string(), &inset, &error))
      << error;
  ASSERT_EQ(inset.width, plain.width);
  ASSERT_EQ(inset.height, plain.height);
  // The view (about 0.4 x 0.3 of the plot area) changed the top-left quadrant.
  int top_left = 0;
  for (int y = 0; y < plain.height / 2; ++y)
    for (int x = 0; x < plain.width / 2; ++x) top_left += plain.At(x, y) != inset.At(x, y);
  EXPECT_GT(top_left, 20000);
  std::ifstream in(figures / "figures.tsv");
  std::stringstream tsv;
  tsv << in.rdbuf();
  EXPECT_NE(tsv.str().find("history_CL_wind_inset.png"), std::string::npos);

  const fs::path bare = render::testing::FreshDirectory("render_command_inset_bare");
  fs::copy_file(dir / "history.csv", bare / "history.csv");
  fs::copy_file(dir / "case.yaml", bare / "case.yaml");
  o.run_dir = bare.string();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RenderCommand(o), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("(run with `upanel run ... --vtk`); --inset sets its last 3-D view into the "
                     "lift history"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(bare / "figures" / "history_CL_wind_inset.png"));
}

TEST(RenderCommand, ACaseFileTheLoaderRefusesIsAnErrorWithItsPosition) {
  std::vector<std::string> report;
  const fs::path dir = MakeRunFolder("render_command_bad_case", &report);
  std::ofstream(dir / "case.yaml") << TinyWingCase("outputs:\n  view: diagonal\n");
  RenderCommandOptions o;
  o.run_dir = dir.string();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RenderCommand(o), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("case.yaml:7:9: outputs.view: expected one of iso, top, front, side, got "
                     "'diagonal'"),
            std::string::npos)
      << err;
}

TEST(RenderCommand, AFolderWithoutHistoryIsAnError) {
  const fs::path dir = render::testing::FreshDirectory("render_command_empty");
  RenderCommandOptions o;
  o.run_dir = dir.string();
  EXPECT_EQ(RenderCommand(o), 1);
}

TEST(RenderCommand, ParsesImageSizes) {
  int w = 0, h = 0;
  EXPECT_TRUE(ParseImageSize("1024x768", &w, &h));
  EXPECT_EQ(w, 1024);
  EXPECT_EQ(h, 768);
  EXPECT_FALSE(ParseImageSize("1024", &w, &h));
  EXPECT_FALSE(ParseImageSize("10x768", &w, &h));
  EXPECT_FALSE(ParseImageSize("1024x768x2", &w, &h));
}

TEST(RenderCommand, CommandLineRegistersRender) {
  CLI::App app;
  std::function<int()> run;
  AddRenderCommand(app, &run);
  const fs::path dir = render::testing::FreshDirectory("render_command_cli");
  const std::string d = dir.string();
  const char* argv[] = {"upanel", "render", d.c_str(), "--view", "side", "--size", "64x48"};
  app.parse(7, const_cast<char**>(argv));
  EXPECT_TRUE(static_cast<bool>(run));
  const char* bad[] = {"upanel", "render", d.c_str(), "--view", "under"};
  CLI::App app2;
  AddRenderCommand(app2, &run);
  EXPECT_THROW(app2.parse(5, const_cast<char**>(bad)), CLI::ParseError);
  const char* camera[] = {"upanel", "render", d.c_str(), "--camera", "1,2"};
  CLI::App app3;
  AddRenderCommand(app3, &run);
  EXPECT_THROW(app3.parse(5, const_cast<char**>(camera)), CLI::ParseError);

  // `upanel run`'s flags fill RenderRunOptions.
  CLI::App app4;
  CLI::App* sub = app4.add_subcommand("run");
  RenderRunOptions o;
  AddRenderRunFlags(sub, &o);
  const char* run_args[] = {"upanel", "run", "--vtk", "--images", "--every", "3", "--view", "top",
                            "--size", "640x480", "--camera", "0,0,9,0,0,0,-1,0,0"};
  app4.parse(12, const_cast<char**>(run_args));
  EXPECT_TRUE(o.vtk);
  EXPECT_TRUE(o.images);
  EXPECT_EQ(o.every, 3);
  EXPECT_EQ(o.view, render::ViewPreset::kTop);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 480);
  ASSERT_TRUE(o.camera.has_value());
  EXPECT_EQ(o.camera->view_up, Vec3(-1, 0, 0));
}

}  // namespace
}  // namespace upanel
