// The output schema: the files RunCase writes into a run folder and the columns of its tables,
// each column with its name, unit and one-line meaning, written down once. RunCase writes every
// table's header row and its column comment lines from the lists below; fit/ and render/ name the
// columns they read through the constants (render's axis titles take their units from here), so
// a writer and its readers cannot drift apart.
//
// Adding a column to a table: one line in that table's list (in header order), and the writer
// setting the value in its CsvRow (run_driver.cc). A writer that forgets the value fails with a
// std::logic_error naming the column instead of shifting the cells after it. A column another
// module refers to by name also gets a named constant in `columns`.
//
// Names carry their unit as a suffix (_s, _m, _deg, _deg_s, _m_s, _m2_s); `unit` is "-" for a
// dimensionless number and "" for a text column. Coefficients are on q = rho V_ref^2 / 2 and the
// reference values the history's comment lines state.
#pragma once

#include <array>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace upanel {

struct OutputColumn {
  const char* name;     // the header cell
  const char* unit;     // "-" dimensionless, "" text, else e.g. "m", "deg/s", "m^2/s"
  const char* meaning;  // one line, written as a '#' comment above the header
};

// The files of a run folder.
namespace output_files {
inline constexpr const char* kCase = "case.yaml";
inline constexpr const char* kHistory = "history.csv";
inline constexpr const char* kSummary = "summary.json";
inline constexpr const char* kSections = "sections.csv";
inline constexpr const char* kSectionsHistory = "sections_history.csv";
inline constexpr const char* kChordwise = "chordwise.csv";
inline constexpr const char* kRotorChordwise = "rotor_chordwise.csv";
inline constexpr const char* kSpanwise = "spanwise.csv";
inline constexpr const char* kWakeVortices = "wake_vortices.csv";
inline constexpr const char* kProbes = "probes.csv";
}  // namespace output_files

namespace columns {

// history.csv, both modes.
inline constexpr OutputColumn kStep{"step", "-", "the time step of the row, counted from 1"};
inline constexpr OutputColumn kTime{"time_s", "s", "time since the impulsive start"};
// history.csv, 3-D.
inline constexpr OutputColumn kVtOverC{"Vt_over_c", "-", "chords travelled, V_ref t / c"};
inline constexpr OutputColumn kX0{"x0_m", "m", "body origin, inertial x"};
inline constexpr OutputColumn kY0{"y0_m", "m", "body origin, inertial y"};
inline constexpr OutputColumn kZ0{"z0_m", "m", "body origin, inertial z (up)"};
inline constexpr OutputColumn kPhi{"phi_deg", "deg", "Euler roll angle phi"};
inline constexpr OutputColumn kTheta{"theta_deg", "deg", "Euler pitch angle theta, nose up positive"};
inline constexpr OutputColumn kPsi{"psi_deg", "deg", "Euler yaw angle psi"};
inline constexpr OutputColumn kPhiRate{"phi_rate_deg_s", "deg/s", "Euler-angle rate dphi/dt"};
inline constexpr OutputColumn kThetaRate{"theta_rate_deg_s", "deg/s", "Euler-angle rate dtheta/dt"};
inline constexpr OutputColumn kPsiRate{"psi_rate_deg_s", "deg/s", "Euler-angle rate dpsi/dt"};
inline constexpr OutputColumn kAlpha{"alpha_deg", "deg",
                                     "incidence of the relative wind w at the reference point, "
                                     "atan2(w_z, w_x)"};
inline constexpr OutputColumn kBeta{"beta_deg", "deg", "sideslip of the relative wind, asin(w_y / |w|)"};
inline constexpr OutputColumn kCLWind{"CL_wind", "-",
                                      "lift along (w x y_body) normalised (up for small alpha)"};
inline constexpr OutputColumn kCDWind{"CD_wind", "-", "drag along the relative wind w"};
// Far field, beside the pressure CD: the present Kutta doublets on the shedding lines projected
// along the wind with a flat, straight wake behind them (trefftz_drag.h), not the rolled-up wake.
inline constexpr OutputColumn kCDiTrefftz{"CDi_trefftz", "-",
                                          "Trefftz-plane induced drag of the present Kutta doublets, "
                                          "flat straight wake along the wind"};
inline constexpr OutputColumn kCLTrefftz{"CL_trefftz", "-",
                                         "lift of the same Trefftz-plane trace, rho V_ref Gamma "
                                         "integrated over the span / (q S)"};
inline constexpr OutputColumn kCYWind{"CY_wind", "-", "side force along CL_dir x CD_dir (starboard)"};
inline constexpr OutputColumn kCXBody{"CX_body", "-", "force F_body,x / (q S), body axes"};
inline constexpr OutputColumn kCYBody{"CY_body", "-", "force F_body,y / (q S), body axes"};
inline constexpr OutputColumn kCZBody{"CZ_body", "-", "force F_body,z / (q S), body axes"};
inline constexpr OutputColumn kClRoll{"Cl_roll", "-",
                                      "Cl (roll) = -M_x / (q S b): right wing down positive"};
inline constexpr OutputColumn kCmPitch{"Cm_pitch", "-", "Cm (pitch) = +M_y / (q S c): nose up positive"};
inline constexpr OutputColumn kCnYaw{"Cn_yaw", "-", "Cn (yaw) = -M_z / (q S b): nose right positive"};
inline constexpr OutputColumn kWakePanels{"wake_panels", "-", "wake panels after the step"};
inline constexpr OutputColumn kLinearResidual{"linear_residual", "-",
                                              "|A mu - b| / |b| of the step's linear solve"};
// After the columns above: one per component (NAME as in the case), then revolutions when the
// motion has a rotation or coning law.
inline constexpr OutputColumn kComponentCL{"CL_wind[NAME]", "-",
                                           "one component's CL_wind on the same reference values"};
inline constexpr OutputColumn kRevolutions{
    "revolutions", "-",
    "rotation angle / 360 deg (runs with a rotor, the first rotor's; else rotation or coning)"};
// Then, per rotor (NAME the rotor's name) and per blade (NAME.bladeK), RotorLoads' coefficients
// on rho pi R^2 (Omega R)^2 (rotor_loads.h); FM per rotor only.
inline constexpr OutputColumn kRotorCT{"CT[NAME]", "-",
                                       "thrust along the rotor axis / (rho pi R^2 (Omega R)^2)"};
inline constexpr OutputColumn kRotorCQ{"CQ[NAME]", "-",
                                       "shaft torque / (rho pi R^2 (Omega R)^2 R), about the axis"};
inline constexpr OutputColumn kRotorCP{"CP[NAME]", "-",
                                       "shaft power / (rho pi R^2 (Omega R)^3), equal to CQ"};
inline constexpr OutputColumn kRotorFM{"FM[NAME]", "-",
                                       "figure of merit CT^1.5 / (sqrt(2) CP), 0 unless CT, CP > 0"};
// history.csv, 2-D.
inline constexpr OutputColumn kVtOverC2D{"Vt_over_c", "-", "chords travelled, V t / c"};
inline constexpr OutputColumn kAlpha2D{"alpha_deg", "deg", "alpha0 + theta(t), nose up positive"};
inline constexpr OutputColumn kHeave{"heave_m", "m", "the pivot's Z, up positive"};
inline constexpr OutputColumn kCL{"CL", "-", "F_Z / (q c), normal to the flight path, up"};
inline constexpr OutputColumn kCD{"CD", "-", "F_X / (q c), along the flight path, opposing the motion"};
inline constexpr OutputColumn kCm{"Cm", "-", "moment about the moment point / (q c^2), nose up positive"};
inline constexpr OutputColumn kBoundCirculation{"bound_circulation", "m^2/s",
                                                "mu_upper - mu_lower at the trailing edge, about +y"};
inline constexpr OutputColumn kWakeCirculation{"wake_circulation", "m^2/s",
                                               "sum of the wake vortices, about +y (Kelvin: "
                                               "bound + wake = 0)"};
// sections.csv, sections_history.csv, chordwise.csv.
inline constexpr OutputColumn kComponent{"component", "", "the component's name"};
inline constexpr OutputColumn kSpanStation{"span_station_m", "m", "the strip's centre, body y"};
inline constexpr OutputColumn kSectionChord{"chord_m", "m", "the strip's local chord"};
inline constexpr OutputColumn kLocalSpeed{"local_speed_m_s", "m/s", "|onset| at the quarter chord"};
inline constexpr OutputColumn kSectionCl{"cl", "-", "section lift on the local speed and chord"};
inline constexpr OutputColumn kSectionCd{"cd", "-", "section drag on the local speed and chord"};
inline constexpr OutputColumn kSectionCm{"cm_c4", "-",
                                         "section moment about the quarter chord, nose up positive"};
inline constexpr OutputColumn kSectionClRef{"cl_ref", "-", "section lift on V_ref, L' / (q_ref c)"};
inline constexpr OutputColumn kStation{"station_m", "m", "the span station asked for"};
inline constexpr OutputColumn kStripStation{"strip_station_m", "m",
                                            "centre of the strip nearest to the station"};
inline constexpr OutputColumn kSurface{"surface", "",
                                      "upper or lower; sheet on a thin surface, whose cp is the "
                                      "jump Cp_lower - Cp_upper"};
inline constexpr OutputColumn kXOverC{"x_over_c", "-", "panel centre along the local chord from the LE"};
inline constexpr OutputColumn kCp{"cp", "-", "pressure coefficient on the reference speed"};
// spanwise.csv (with kStep, kTime, kComponent, kSpanStation, kSurface, kCp).
inline constexpr OutputColumn kXStation{"x_station_m", "m", "the body x station asked for"};
inline constexpr OutputColumn kEtaLocal{"y_over_semispan", "-",
                                        "span station over the local semispan s(x) at the "
                                        "station (the leading edges at -1 and 1)"};
inline constexpr OutputColumn kStationXOverC{"station_x_over_c", "-",
                                             "the station along the strip's chord from its LE"};
inline constexpr OutputColumn kSemispan{"semispan_m", "m",
                                        "the local semispan s(x) on the point's side"};
// sections.csv and sections_history.csv of a case with a rotor (after the columns above), and
// rotor_chordwise.csv.
inline constexpr OutputColumn kROverR{"r_over_R", "-",
                                      "distance from the rotor axis / R: the strip centre's "
                                      "(sections), the station asked for (rotor_chordwise); nan "
                                      "off rotor blades"};
// rotor_chordwise.csv (outputs.rotor_stations; solver/loads/blade_chordwise.h).
inline constexpr OutputColumn kRadius{"r_m", "m", "r = r_over_R R, distance from the rotor axis"};
inline constexpr OutputColumn kStripInner{"strip_inner_m", "m",
                                          "span station of the strip inboard of r (interpolated from)"};
inline constexpr OutputColumn kStripOuter{"strip_outer_m", "m",
                                          "span station of the strip outboard of r (equal to "
                                          "strip_inner_m: that one strip taken)"};
inline constexpr OutputColumn kOuterWeight{"outer_weight", "-",
                                           "w, r = (1 - w) strip_inner_m + w strip_outer_m; values "
                                           "interpolated with the same weights"};
inline constexpr OutputColumn kStationSpeed{"local_speed_m_s", "m/s",
                                            "the section's local speed, interpolated (Omega r in "
                                            "hover)"};
inline constexpr OutputColumn kCpLocal{"cp_local", "-",
                                       "pressure coefficient on the local speed local_speed_m_s, "
                                       "not on V_ref"};
// wake_vortices.csv (2-D).
inline constexpr OutputColumn kWakeX{"x_m", "m", "vortex position, inertial X"};
inline constexpr OutputColumn kWakeZ{"z_m", "m", "vortex position, inertial Z"};
inline constexpr OutputColumn kWakeVortexCirculation{"circulation_m2_s", "m^2/s",
                                                     "vortex circulation, about +y"};

// probes.csv (solver/simulation/field_probes.h).
inline constexpr OutputColumn kProbe{"probe", "-", "the probe's index in outputs.probes, from 0"};
inline constexpr OutputColumn kProbeX{"x_m", "m", "the probe's position, inertial X"};
inline constexpr OutputColumn kProbeY{"y_m", "m", "the probe's position, inertial Y"};
inline constexpr OutputColumn kProbeZ{"z_m", "m", "the probe's position, inertial Z (up)"};
inline constexpr OutputColumn kProbeInside{"inside", "-",
                                           "1 inside a closed body (velocity and cp then nan)"};
inline constexpr OutputColumn kProbeU{"u_m_s", "m/s", "fluid velocity, inertial X"};
inline constexpr OutputColumn kProbeV{"v_m_s", "m/s", "fluid velocity, inertial Y"};
inline constexpr OutputColumn kProbeW{"w_m_s", "m/s", "fluid velocity, inertial Z"};
inline constexpr OutputColumn kProbeURel{"u_rel_m_s", "m/s",
                                         "fluid velocity relative to the body, body x"};
inline constexpr OutputColumn kProbeVRel{"v_rel_m_s", "m/s",
                                         "fluid velocity relative to the body, body y"};
inline constexpr OutputColumn kProbeWRel{"w_rel_m_s", "m/s",
                                         "fluid velocity relative to the body, body z"};
inline constexpr OutputColumn kProbePhi{"phi_m2_s", "m^2/s",
                                        "perturbation potential (to 17 digits: a resumed run "
                                        "continues its dphi/dt from it)"};
inline constexpr OutputColumn kProbeCp{"cp", "-",
                                       "unsteady Bernoulli pressure coefficient, body frame, on V_ref"};
}  // namespace columns

// The tables, in header order.
inline constexpr std::array kHistory3DColumns{
    columns::kStep,        columns::kTime,         columns::kVtOverC,       columns::kX0,
    columns::kY0,          columns::kZ0,           columns::kPhi,           columns::kTheta,
    columns::kPsi,         columns::kPhiRate,      columns::kThetaRate,     columns::kPsiRate,
    columns::kAlpha,       columns::kBeta,         columns::kCLWind,        columns::kCDWind,
    columns::kCDiTrefftz,  columns::kCLTrefftz,    columns::kCYWind,        columns::kCXBody,
    columns::kCYBody,      columns::kCZBody,       columns::kClRoll,        columns::kCmPitch,
    columns::kCnYaw,       columns::kWakePanels,   columns::kLinearResidual,
};
inline constexpr std::array kHistory2DColumns{
    columns::kStep, columns::kTime, columns::kVtOverC2D, columns::kAlpha2D, columns::kHeave,
    columns::kCL,   columns::kCD,   columns::kCm,        columns::kBoundCirculation,
    columns::kWakeCirculation,
};
inline constexpr std::array kSectionColumns{
    columns::kStep,        columns::kTime,       columns::kComponent,  columns::kSpanStation,
    columns::kSectionChord, columns::kLocalSpeed, columns::kSectionCl,  columns::kSectionCd,
    columns::kSectionCm,   columns::kSectionClRef,
};
inline constexpr std::array kChordwiseColumns{
    columns::kStep,    columns::kTime,    columns::kComponent, columns::kStation,
    columns::kStripStation, columns::kSurface, columns::kXOverC, columns::kCp,
};
inline constexpr std::array kSpanwiseColumns{
    columns::kStep,        columns::kTime,     columns::kComponent, columns::kXStation,
    columns::kSpanStation, columns::kEtaLocal, columns::kSemispan,  columns::kStationXOverC,
    columns::kSurface,     columns::kCp,
};
inline constexpr std::array kRotorChordwiseColumns{
    columns::kStep,        columns::kTime,        columns::kComponent,   columns::kROverR,
    columns::kRadius,      columns::kStripInner,  columns::kStripOuter,  columns::kOuterWeight,
    columns::kStationSpeed, columns::kSurface,    columns::kXOverC,      columns::kCpLocal,
};
inline constexpr std::array kProbeColumns{
    columns::kStep,      columns::kTime,       columns::kProbe,     columns::kProbeX,
    columns::kProbeY,    columns::kProbeZ,     columns::kProbeInside, columns::kProbeU,
    columns::kProbeV,    columns::kProbeW,     columns::kProbeURel, columns::kProbeVRel,
    columns::kProbeWRel, columns::kProbePhi,   columns::kProbeCp,
};
inline constexpr std::array kWakeVortexColumns{
    columns::kWakeX, columns::kWakeZ, columns::kWakeVortexCirculation,
};

// "CL_wind[NAME]" of one component, and whether a header cell is one.
std::string ComponentCLColumn(const std::string& component);
// A rotor column for rotor (or blade) NAME: RotorColumn(kRotorCT, "main") is "CT[main]"; and
// back, the NAME of a column of that kind ("CT[main]" gives "main"), empty for other columns.
std::string RotorColumn(const OutputColumn& column, const std::string& name);
std::string RotorOfColumn(const OutputColumn& column, std::string_view name);
bool IsComponentCLColumn(std::string_view name);

// The column of any table above called `name` (a component's CL_wind[NAME] gives kComponentCL),
// or nullptr. Columns of one name in several tables share their unit.
const OutputColumn* FindOutputColumn(std::string_view name);

// "# NAME [UNIT]: MEANING" per column ("# NAME: MEANING" for text), the lines above a header.
void WriteColumnComments(std::ostream& out, std::span<const OutputColumn> columns);

}  // namespace upanel
