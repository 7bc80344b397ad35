// Case: one run as a case file (YAML) describes it, validated and with the solver inputs built.
// LoadCase reads and checks the whole file before anything runs; RunCase (run_driver.h) runs it.
// The YAML library stays inside the .cc files: nothing here needs it.
//
// The schema (every key, its default and its unit) is written down once, in the comment at the
// top of case_file.cc. Two groups of fields:
// - the specification (name, components, motion, reference, simulation, outputs) as the file
//   states it, every default filled in, angles in degrees as written, file paths made absolute;
//   WriteResolvedCase writes exactly this back, so a written case loads to the same Case;
// - the solver inputs built from it (a Mesh, MotionOptions and SimulationOptions for 3-D, an
//   Airfoil and the two_d options for 2-D), in SI units and radians.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "solver/case_io/case_error.h"
#include "solver/case_io/sweep_plan.h"
#include "solver/geometry/airfoil.h"
#include "solver/geometry/fuselage.h"
#include "solver/geometry/mesh.h"
#include "solver/geometry/rotor_builder.h"
#include "solver/kinematics/motion.h"
#include "solver/simulation/flow_field.h"
#include "solver/simulation/simulation.h"
#include "solver/two_d/motion_2d.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel {

enum class CaseMode { k3D, k2D };

// A section shape: a NACA 4-digit designation, a Selig-format file or (thin wings only) a flat
// plate.
struct CaseAirfoil {
  std::string naca;  // the four digits ("0012"), or empty when `file` or `flat` is used
  std::string file;  // absolute path of a Selig file
  bool flat = false; // `airfoil: flat`, Airfoil::FlatPlate
  // `airfoil: {bevelled_plate: {thickness, bevel}}` (Airfoil::BevelledPlate) when thickness > 0.
  double plate_thickness = 0.0, plate_bevel = 0.0;
};

struct CaseWingSection {
  Vec3 leading_edge = Vec3::Zero();  // [m], before `position` is added
  double chord = 1.0;                // [m]; 0 allowed at a thin wing's tip
  double twist_deg = 0.0;            // about the section quarter chord, nose up +
  CaseAirfoil airfoil;
};

struct CaseWing {
  std::string name = "wing";
  // Either a straight-tapered planform (use_sections false) or explicit sections.
  bool use_sections = false;
  CaseAirfoil airfoil;
  double span = 0.0;        // [m], tip to tip when mirror
  double root_chord = 0.0;  // [m]
  double taper = 1.0;       // 0 allowed when thin (a pointed tip)
  double sweep_deg = 0.0;   // leading edge
  double dihedral_deg = 0.0;
  double twist_deg = 0.0;   // tip twist, linear from zero at the root
  std::vector<CaseWingSection> sections;
  // Both forms.
  double incidence_deg = 0.0;        // whole wing about its root quarter chord (y axis), nose up +
  Vec3 position = Vec3::Zero();      // root leading edge [m]
  bool mirror = true;
  bool thin = false;                 // the mean surface as a zero-thickness sheet (WingOptions::thin)
  int chordwise_panels = 12;         // per surface (per strip of a thin wing)
  int spanwise_panels = 10;          // per half (mirror) or per segment
  Spacing chordwise_spacing = Spacing::kCosine;
  Spacing spanwise_spacing = Spacing::kUniform;
  // shedding: [trailing_edge, leading_edge]: a leading-edge sheet too (WingOptions::shed_leading_edge).
  bool shed_leading_edge = false;
  // separation_lines: polylines [m, body axes] along the wing's panel edges that shed sheets too
  // (solver/geometry/separation_line.h), named <name>.sep<N>.
  std::vector<std::vector<Vec3>> separation_lines;
  // The fuselage the wing is joined to (its name), or empty: a free wing. A joined wing's root is
  // cut at the fuselage's side and shares its nodes (solver/geometry/junction_builder.h).
  std::string joined_to;

  // Chord the reduced frequencies refer to when reference.chord is not given.
  double RootChord() const { return use_sections ? sections.front().chord : root_chord; }
};

struct CaseBody {
  enum class Shape { kProfile, kEllipsoid, kSphere };
  std::string name = "body";
  Shape shape = Shape::kProfile;
  std::vector<Vec2> profile;         // (x, r) [m], kProfile
  double semi_axis_x = 0.0;          // ellipsoid a [m]
  double semi_axis_r = 0.0;          // ellipsoid b [m]
  double radius = 0.0;               // sphere [m]
  Vec3 position = Vec3::Zero();      // profile x = 0 on the axis, or the centre [m]
  int axial_panels = 24;
  int circumferential_panels = 24;
};

// A fuselage lofted through cross-sections (solver/geometry/fuselage.h), with the wings joined
// to it. Sections as given; `position` is added to their x and z when the mesh is built.
struct CaseFuselage {
  std::string name = "fuselage";
  std::vector<FuselageSection> sections;
  FuselageEnd nose = FuselageEnd::kPointed;
  double nose_length = 0.0;          // [m]; required unless the nose is flat
  FuselageEnd base = FuselageEnd::kFlat;
  double base_length = 0.0;          // [m]; required unless the base is flat
  Vec3 position = Vec3::Zero();      // [m], y must be 0
  int axial_panels = 24;
  int circumferential_panels = 24;   // around the full section, even
  int disc_rings = 3;                // rings of a flat nose or base
  bool shed_base = false;            // base: {shape: flat, shed: true}: a wake from its rim
};

// A panel mesh from a Gmsh file (solver/case_io/msh_reader.h): its physical groups are the
// components, faces and shedding lines.
struct CaseMeshFile {
  std::string name;                  // the file's stem (for the case's list of names)
  std::string file;                  // absolute path
};

// A rotor of `blades` identical blades spinning about `axis` through `hub` (RotorOptions in
// solver/geometry/rotor_builder.h states the frames, the azimuth and the pitch law).
struct CaseRotor {
  std::string name = "rotor";
  int blades = 0;                    // B (required)
  double radius = 0.0;               // R [m], hub axis to tip (required)
  double root_cutout = 0.2;          // the blade root, r/R
  double root_chord = 0.0;           // [m] at the root; `chord` gives both (required)
  double tip_chord = 0.0;            // [m] at the tip
  CaseAirfoil airfoil;               // (required)
  double collective_deg = 0.0;       // pitch at r/R = 0.75, leading edge towards +axis positive
  double twist_deg = 0.0;            // pitch at the tip minus at the root, linear in r
  double precone_deg = 0.0;          // blades tilted towards +axis
  Vec3 hub = Vec3::Zero();           // [m, body axes]
  Vec3 axis = Vec3::UnitZ();         // unit: the loader normalises the direction the file gives
  // The rate as given: rpm (from_rpm) or omega; `omega` is always the resolved magnitude [rad/s].
  bool from_rpm = false;
  double rpm = 0.0;
  double omega = 0.0;
  RotorDirection direction = RotorDirection::kCcw;  // ccw: right-handed about the axis
  bool thin = false;                 // zero-thickness blades (WingOptions::thin)
  int chordwise_panels = 12;         // per surface (per strip of a thin blade)
  int spanwise_panels = 10;          // per blade
  Spacing chordwise_spacing = Spacing::kCosine;
  Spacing spanwise_spacing = Spacing::kCosine;  // clustered at root and tip
};

using CaseComponent = std::variant<CaseWing, CaseBody, CaseRotor, CaseFuselage, CaseMeshFile>;

// A harmonic law, heave (amplitude in m) or pitch (mean and amplitude in degrees). The frequency
// is kept as given: a reduced frequency k (omega = 2 k V / c_ref) or omega itself; `omega` is
// always the resolved value [rad/s].
struct CaseOscillation {
  bool present = false;
  double mean = 0.0;                 // pitch only [deg]
  double amplitude = 0.0;            // [m] or [deg]
  bool from_reduced_frequency = false;
  double reduced_frequency = 0.0;
  double omega = 0.0;                // [rad/s]
  double phase_deg = 0.0;
};

struct CaseRotation {
  bool present = false;
  bool from_rpm = false;
  Vec3 rates_deg_s = Vec3::Zero();   // (phi', theta', psi'), resolved also from rpm
  double rpm = 0.0;
  char axis = 'z';                   // rpm about body x, y or z
};

struct CaseMotion {
  double speed = 0.0;                // flight speed [m/s]; 2-D default 1
  double alpha_deg = 0.0, beta_deg = 0.0;
  Vec3 pivot = Vec3::Zero();         // body point rotations act about [m] (3-D)
  Vec3 freestream = Vec3::Zero();    // inertial wind [m/s] (3-D)
  double pivot_x = 0.25;             // pitch axis [chords from the LE] (2-D)
  CaseOscillation heave, pitch;
  CaseRotation rotation;             // 3-D
  bool coning = false;
  double coning_rate_deg_s = 0.0;
  bool coning_about_wind = false;  // coning.about: wind (else body_x)
  std::string table;                 // absolute path of a motion CSV (3-D), or empty
};

struct CaseReference {
  // 3-D: zero means "derived by Simulation"; after RunCase the resolved values. In a case with a
  // rotor the loader fills what the file leaves out from the first rotor: area pi R^2, chord the
  // blade's mean chord, span R, speed the tip speed omega R, point the hub.
  double area = 0.0, chord = 0.0, span = 0.0, speed = 0.0;
  Vec3 point = Vec3::Zero();         // moment reference, body axes [m]
  double point_x = 0.25;             // 2-D moment reference [chords from the LE]
};

struct CaseSimulation {
  int steps = 0;
  double time_step = 0.0;            // [s], 0 -> derived
  bool rollup = true;
  int max_rows = 0;                  // 3-D
  double core_radius = 0.0;          // [m], 0 -> derived
  double core_growth_viscosity = WakeOptions().core_growth_viscosity;  // 3-D [m^2/s]
  double newest_row_fraction = WakeOptions().newest_row_fraction;  // 3-D, in (0, 1]
  // 3-D: direct | tree (InfluenceEvaluator's method). The tree is the default: on the gallery
  // cases and the issue 8 reference case its CL stays within 1e-5 of the direct run at every step.
  std::string wake_solver = "tree";
  double wake_accuracy = InfluenceOptions().tree_theta;  // 3-D, tree: opening angle in (0, 1)
  std::string far_wake = "auto";     // 3-D: auto | off (WakeOptions::far_wake)
  double max_revolutions = WakeOptions().max_revolutions;    // 3-D, >= 0
  double surface_standoff = WakeOptions().surface_standoff;  // 3-D, >= 0
  double separation_standoff = WakeOptions().separation_standoff;  // 3-D, > 0
  int junction_potential_points = WakeOptions().junction_potential_points;  // 3-D, >= 1
  int potential_rows = WakeOptions().potential_rows;         // 3-D, >= 0
  double own_potential_chords = WakeOptions().own_potential_chords;  // 3-D, >= 0
  double far_field_factor = 5.0;     // 3-D
  double max_node_step_chords = 1.0; // 3-D
  std::string compressibility = "none";                              // 3-D: none | prandtl_glauert
  double speed_of_sound = SimulationOptions().speed_of_sound;        // 3-D [m/s]
  // Steps between checkpoints (OUT/checkpoint, solver/checkpoint/run_checkpoint.h); 0: none.
  int checkpoint_every = 0;
};

struct CaseOutputs {
  bool sections = false;
  std::vector<double> chordwise_stations;  // [m]
  // Body x stations [m]: each wing's Cp on both sides across its span there (spanwise.csv;
  // solver/loads/spanwise_cut.h).
  std::vector<double> spanwise_stations;
  // r/R of each rotor's own radius: every blade's chordwise Cp on its local speed
  // (rotor_chordwise.csv; solver/loads/blade_chordwise.h).
  std::vector<double> rotor_stations;
  int sections_every = 0;
  // Frames of `upanel run --images` (the command line's --view/--camera/--size win over these).
  std::string view = "iso";                // iso | top | front | side
  std::vector<double> camera;              // empty, or position, focal point [, up [, angle_deg]]
  int image_width = 1024, image_height = 768;  // [pixels]
  // Probes (solver/simulation/field_probes.h): points where probes.csv gives the flow every step,
  // fixed in the body (default) or in the inertial frame [m].
  std::vector<Vec3> probes;
  bool probes_body_frame = true;
  // Flow fields (solver/simulation/flow_field.h, written by solver/case_io/field_writer.h): at
  // every fields_every-th step and the last (0: the last only).
  std::vector<FieldSpec> fields;
  int fields_every = 0;
};

// A transpiration patch (Eq. 11b): panels of one component with a prescribed outward normal
// velocity, an inlet face (negative, the flow drawn in) or an exhaust (positive). The panels are
// a named face of the component (a fuselage's flat nose or base) or those whose centroids lie in
// a box (body axes). The velocity as a fraction of motion.speed or in m/s.
struct CaseTranspiration {
  std::string name;                  // the patch, in the mass-flow balance
  std::string component;             // the component's name
  std::string face;                  // a face of it, or empty when the box is used
  Vec3 box_min = Vec3::Zero(), box_max = Vec3::Zero();  // [m, body axes]
  bool relative = true;              // velocity_ratio (x motion.speed) or normal_velocity [m/s]
  double value = 0.0;
};

// A patch as built: its panels, area and the volume flow it carries out of the body.
struct TranspirationPatch {
  std::string name;
  std::vector<int> panels;
  double area = 0.0;                 // [m^2]
  double normal_velocity = 0.0;      // [m/s], outward
  double flow = 0.0;                 // sum of v_N A [m^3/s]: > 0 out of the body
};

struct CaseGeometry2D {
  CaseAirfoil airfoil;
  int panels = 100;                  // total, split evenly between the two surfaces
  double chord = 1.0;                // [m]
};

struct Case {
  std::string path;                  // the case file as it was named (for messages)
  std::string name;
  CaseMode mode = CaseMode::k3D;
  std::vector<CaseComponent> components;  // 3-D
  CaseGeometry2D geometry_2d;             // 2-D
  CaseMotion motion;
  CaseReference reference;
  CaseSimulation simulation;
  CaseOutputs outputs;
  std::vector<CaseTranspiration> transpiration;  // 3-D
  // The file's `sweep:` axes (sweep_reader.h), for `upanel sweep`; not part of the case a run
  // solves, and not written to the resolved case.yaml.
  SweepSpec sweep;

  // Solver inputs, built by LoadCase from the fields above.
  Mesh mesh;                         // mesh.transpiration set from the patches
  std::vector<TranspirationPatch> transpiration_patches;
  MotionOptions motion_options;
  SimulationOptions simulation_options;
  Airfoil airfoil_2d;
  two_d::Motion2DOptions motion_2d;
  two_d::Simulation2DOptions simulation_2d;

  // Sum of the patches' flows [m^3/s]: zero when the inlets and exhausts balance.
  double NetTranspirationFlow() const;
  // Whether the balance closes: |net| within 1 % of the larger of the total inflow and outflow
  // (a panelled inlet and exhaust of the same area ratio differ by a few tenths of a per cent
  // when their rings' panels are spaced differently).
  bool TranspirationCloses() const;

  // Names of the components in mesh order (3-D).
  std::vector<std::string> ComponentNames() const;
  // The first rotor of a 3-D case, or null.
  const CaseRotor* FirstRotor() const;
  // True when the case has a rotor or the motion has a rotation or coning law (history.csv
  // then counts revolutions), and the rate used to count them [rad/s]: the first rotor's omega,
  // else the body's rotation rate, else the coning rate.
  bool RotationDominated() const;
  double RevolutionRate() const;
  // The period of the prescribed motion [s]: the slowest of the pitch and heave oscillations,
  // else one revolution (RevolutionRate); 0 for a motion with no period (an impulsive start).
  double MotionPeriod() const;
  // The chord reduced frequencies refer to (k = omega c / (2 V), V = motion.speed):
  // reference.chord when given (in a case with a rotor, by default the blade's mean chord), else
  // the first wing's root chord (3-D), the chord (2-D); 0 when there is none.
  double FrequencyChord() const;
};

// Reads, overrides, validates and builds a case. `overrides` are "key.path=value" strings
// (list entries by index, the value parsed as YAML) applied to the YAML tree before validation.
// Throws CaseError (message format in case_error.h) for any problem; never writes anything.
Case LoadCase(const std::string& path, const std::vector<std::string>& overrides = {});
// The same for YAML text already in memory; `path` names it in messages and anchors relative
// file names (its folder).
Case LoadCaseFromString(const std::string& text, const std::string& path,
                        const std::vector<std::string>& overrides = {});

// Writes the case's specification as a YAML case file, every default present, numbers in the
// shortest form that reads back to the same double, so LoadCase of the result gives the same
// solver inputs.
void WriteResolvedCase(const Case& c, std::ostream& out);

}  // namespace upanel
