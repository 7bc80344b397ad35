// ReadMsh: a Gmsh mesh file (MSH 4.1 or 2.2, ASCII or binary, read by the Gmsh library) as a
// Mesh, for the case file's `mesh: {file: ...}` geometry (mesh_file_reader.h). The inverse of
// WriteMsh (msh_writer.h): a file `upanel mesh` wrote reads back to the same nodes, panels,
// components, faces and shedding lines in the same order.
//
// What the file must hold (physical groups name everything):
// - Components: surface groups (dimension 2) named "<component>"; every 3-node triangle and
//   4-node quadrilateral in exactly one of them, nodes counter-clockwise seen from the fluid.
//   Panels in the order of the components' smallest element tag, each component's by tag.
// - Faces: surface groups named "<component>.<face>", their elements in that component.
// - Shedding lines: curve groups (dimension 1) of 2-node line elements lying on panel edges,
//   one open chain each, named as the line ("wing.te"); a name holding ".le" is a separation
//   line (a leading edge). "<line>.start_path" / "<line>.end_path": the body nodes its wake edge
//   follows (SheddingLine::start_path / end_path). A line "<component>.base_<side>" of a
//   component with a face "base", running round that face's rim, is an open base's rim
//   (SheddingLine::open_base, as Fuselage's shed_base writes it): its side panels are its upper
//   panels and the face is open.
// - A component with edges of one panel (not shared with another component) is a thin sheet;
//   components that share edges form one assembly (Component::assembly).
// Throws MshError naming the file and the group, element or node that is wrong, or Gmsh's own
// message for a file it cannot read.
#pragma once

#include <stdexcept>
#include <string>

#include "solver/geometry/mesh.h"

namespace upanel {

class MshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Whether this build reads .msh files (the Gmsh library was found).
bool MshReadingAvailable();

Mesh ReadMsh(const std::string& path);

}  // namespace upanel
