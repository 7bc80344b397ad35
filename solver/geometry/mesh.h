// Mesh: the body surface as quadrilateral panels in the body frame, grouped into named components,
// with the edges that shed a wake. Owned by Simulation; built by WingBuilder, BodyOfRevolution or
// by hand; checked by MeshCheck before a run.
//
// Conventions (every builder must follow them):
// - Body axes: x aft (leading edge to trailing edge), y to starboard (right span), z up.
// - A panel is four node indices, counter-clockwise seen from the fluid side, so that the normal
//   n = (p3 - p1) x (p4 - p2) points into the fluid. A triangle repeats its last node (i3 == i2 or
//   i3 == i0 are both accepted; a degenerate edge has zero length).
// - A shedding line is an ordered chain of body nodes (a trailing edge or a separation line). Edge k
//   runs from nodes[k] to nodes[k+1] and separates upper_panels[k] (the side the wake normal points
//   to) from lower_panels[k]. The Kutta condition sets the newest wake row's doublet to
//   mu[upper] - mu[lower].
// - A thin component (Component::thin) is an open doublet sheet, the mean surface of a
//   zero-thickness wing: its panels carry a flow-tangency (Neumann) condition and no source, and
//   its normal points to the side called upper. On a sheet's shedding line lower_panels[k] is -1
//   and the Kutta condition is mu_wake = mu[upper]: the sheet edge panel traverses edge k as
//   nodes[k] -> nodes[k+1], as an upper panel does, so that sheet and wake are one oriented sheet.
//   Its other open edges (leading edge, tips) are free edges, where the doublet falls to zero.
// - A strip is a chordwise ring of panels of a wing (one spanwise station), used for section loads
//   and chordwise Cp; builders that know their grid fill it, hand-made meshes may leave it empty.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "solver/geometry/vec.h"
#include "solver/kinematics/component_frame.h"

namespace upanel {

struct SheddingLine {
  std::vector<int> nodes;          // nodes.size() == upper_panels.size() + 1
  std::vector<int> upper_panels;
  std::vector<int> lower_panels;
  std::string name;                // e.g. "wing.te", "delta.le_left"
  // A separation line (a leading edge): its sheet rolls over the body instead of trailing
  // downstream from it, so the Trefftz-plane analysis does not apply.
  bool separation = false;
  // Where the line's first (last) node lies on a thick body of another component (a wing root on a
  // fuselage, JunctionBuilder): a chain of that body's nodes from it downstream along the surface
  // (empty: a free end). The wake's edge from that end runs along the chain, as the root's trailing
  // vorticity does on the body, instead of a free edge vortex grazing the body's collocation
  // points; past the chain's last node it goes on along body x (simulation.cc says why).
  std::vector<int> start_path, end_path;
  // A line round the rim of a base open to the separated region behind it (Fuselage's
  // shed_base). Its lower side is that region, not a panel (lower_panels -1 on a thick body); the
  // flow passes through `open_face` (the base's panels: no source, sigma = 0, unless a
  // transpiration patch on them says otherwise) into the region, whose fluid moves with the
  // body across the face's axis (its area-weighted normal through its centroid: the
  // slender-body picture of the dead air behind a blunt base, which carries the body's cross-flow
  // momentum downstream). So the Kutta condition sheds mu_upper + v_onset_perp . r at the edge,
  // r from that axis: the jump from the outer potential to that region's (simulation.cc).
  bool open_base = false;
  std::vector<int> open_face;
};

struct Strip {
  std::vector<int> panels;         // chordwise order, lower TE -> LE -> upper TE; LE -> TE on a sheet
  double span_station = 0.0;       // spanwise coordinate of the strip centre [m] (body y, or r for blades)
  double chord = 0.0;              // local chord [m]
  double width = 0.0;              // spanwise width of the strip [m]
  Vec3 leading_edge_body = Vec3::Zero();
  Vec3 trailing_edge_body = Vec3::Zero();
};

// A named set of a component's panels: a face a builder marks (a fuselage's flat nose or base) or
// a physical group of an imported mesh, for transpiration patches and reports.
struct PanelGroup {
  std::string name;
  std::vector<int> panels;  // mesh panel indices
};

struct Component {
  std::string name;
  int first_panel = 0;             // panels [first_panel, first_panel + panel_count) belong to it
  int panel_count = 0;
  bool lifting = false;            // has shedding lines
  bool thin = false;               // an open doublet sheet with a Neumann condition (see above)
  // Its motion relative to the body (a rotor's hub rotation); nodes are in this frame, which is
  // the body frame at t = 0. Fixed in the body by default.
  ComponentFrame frame;
  std::vector<Strip> strips;
  std::vector<PanelGroup> faces;
  // Components with the same assembly number (>= 0) share nodes along their junctions and close one
  // surface together (JunctionBuilder's fuselage and the wings on it); -1: closed on its own.
  int assembly = -1;
};

class Mesh {
 public:
  std::vector<Vec3> nodes_body;
  std::vector<std::array<int, 4>> panels;
  std::vector<Component> components;
  std::vector<SheddingLine> shedding_lines;
  // Optional per-panel transpiration (outward normal velocity) [m/s]; empty means none.
  std::vector<double> transpiration;
  // Where a mesh read from a file (`mesh: {file}`, ReadMsh) has each panel and node: the file's
  // element and node tags, so that CheckMesh's messages name what the user can find in the file.
  // Empty for a built mesh; -1 for the panels and nodes of a built mesh appended to a read one.
  std::vector<long long> file_element_tags;
  std::vector<long long> file_node_tags;

  int PanelCount() const { return static_cast<int>(panels.size()); }
  int NodeCount() const { return static_cast<int>(nodes_body.size()); }

  // Appends `other` (nodes, panels, components, strips, lines), renumbering its indices.
  void Append(const Mesh& other);
  // Index of the component that owns `panel`.
  int ComponentOf(int panel) const;
  // Per panel: whether it belongs to a thin component (a doublet sheet).
  std::vector<bool> SheetPanels() const;
  // Rigidly moves all nodes: x' = rotation * (x - pivot) + pivot + translation.
  void Transform(const Mat3& rotation, const Vec3& pivot, const Vec3& translation);
};

// Rotates a degenerate quadrilateral (one repeated consecutive node) so that the repeated pair
// sits in slots 2 and 3, the triangle form named above (i3 == i2); the cyclic order, and so the
// normal, is unchanged. Other quadrilaterals come back as they are.
std::array<int, 4> TriangleLast(const std::array<int, 4>& q);

}  // namespace upanel
