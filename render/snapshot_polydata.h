// VTK poly data of one SimulationSnapshot, in the inertial frame: the body surface (all of it or
// one component), the wake panels, and the wake's vortex lines. Shared by the XML writers
// (vtk_export) and the 3-D scenes (scene), so that files and pictures show the same numbers.
// The reverse, SnapshotFromPolyData, rebuilds the parts of a snapshot a scene needs from files
// read back (upanel render DIR).
//
// Array names carry their units (SI); vectors are in inertial axes:
//   body cells  Cp [-] (on a thin sheet the jump dCp), Cp_upper and Cp_lower (each side of a sheet,
//               only when the mesh has sheets), mu_m2_s (doublet), sigma_m_s (source),
//               velocity_m_s (surface velocity relative to the body, 3 components), normal (unit,
//               into the fluid), transpiration_m_s (outward v_N, only when the case has
//               transpiration patches), component (index), panel (index in the mesh, so a
//               component piece maps back)
//   wake cells  mu_m2_s (doublet strength), age_s (time since shed)
//   wake lines  circulation_m2_s (net circulation of the vortex segment, along its direction)
//   field data  TimeValue [s] (the name ParaView reads a time from), step
// A mesh panel that repeats a node (a triangle) becomes a triangle; quads stay quads.
#pragma once

#include <string>

#include <vtkSmartPointer.h>

#include "solver/simulation/snapshot.h"

class vtkPolyData;

namespace upanel::render {

namespace array_names {
inline constexpr const char* kCp = "Cp";
// On a thin sheet, each side's Cp (the normal side is upper); on a thick panel both are Cp.
inline constexpr const char* kCpUpper = "Cp_upper";
inline constexpr const char* kCpLower = "Cp_lower";
inline constexpr const char* kMu = "mu_m2_s";
inline constexpr const char* kSigma = "sigma_m_s";
inline constexpr const char* kVelocity = "velocity_m_s";
inline constexpr const char* kNormal = "normal";
inline constexpr const char* kTranspiration = "transpiration_m_s";
inline constexpr const char* kComponent = "component";
inline constexpr const char* kPanel = "panel";
inline constexpr const char* kSheet = "sheet";  // 1 on a thin sheet: its Cp is the jump dCp
inline constexpr const char* kAge = "age_s";
inline constexpr const char* kCirculation = "circulation_m2_s";
inline constexpr const char* kTime = "TimeValue";
inline constexpr const char* kStep = "step";
}  // namespace array_names

// The body surface; `component` >= 0 keeps only that component's panels (and the nodes they
// use). Per-panel arrays that the snapshot leaves empty are left out.
vtkSmartPointer<vtkPolyData> BodySurfacePolyData(const SimulationSnapshot& snapshot,
                                                 int component = -1);
// The wake panels (quads) with their doublet strength and age.
vtkSmartPointer<vtkPolyData> WakePanelPolyData(const SimulationSnapshot& snapshot);
// The wake as vortex lines: every distinct panel edge once, with the net circulation of the
// panels on its two sides (a vortex-ring sheet's filaments). Edges whose panels cancel to round-off
// are kept, so the lattice stays visible.
vtkSmartPointer<vtkPolyData> WakeLinePolyData(const SimulationSnapshot& snapshot);

// Rebuilds a snapshot's geometry and per-panel values from poly data written by the functions
// above (surface, and optionally wake; either may be null). Time and step come from field data.
// False with a message when a required array (Cp) is missing or has the wrong size.
bool SnapshotFromPolyData(vtkPolyData* surface, vtkPolyData* wake, SimulationSnapshot* snapshot,
                          std::string* error);

}  // namespace upanel::render
