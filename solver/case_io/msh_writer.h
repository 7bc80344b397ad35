// WriteMsh: a Mesh as a Gmsh mesh file (MSH 4.1, ASCII), for `upanel mesh` and for reading the
// geometry into Gmsh or any MSH reader. Called by the CLI's mesh command.
//
// What the file holds:
// - Nodes: every mesh node once (tags 1..N in Mesh order), classified on the first surface.
// - Surfaces (dimension 2): one entity per component, and one more per named face of it
//   (Component::faces, a fuselage's flat nose or base), so that every panel lies on exactly one
//   entity. Quadrilaterals (element type 3) and triangles (type 2, a panel with a repeated node)
//   in Mesh panel order, element tag = panel index + 1, their nodes in the panel's order (the
//   normal into the fluid, as mesh.h states).
// - Curves (dimension 1): one entity per shedding line, its edges as line elements (type 1) in
//   the line's order (SheddingLine::nodes), tags after the panels'; and one per wake path along
//   the body (SheddingLine::start_path / end_path), from the line's end.
// - Physical groups, named: "<component>" (dimension 2) on a component's entities, "<component>.
//   <face>" on a face's entity, "<line name>" (dimension 1) on a shedding line's entity and
//   "<line name>.start_path" / ".end_path" on its paths'. msh_reader.h reads it back.
#pragma once

#include <ostream>

#include "solver/geometry/mesh.h"

namespace upanel {

void WriteMsh(const Mesh& mesh, std::ostream& out);

}  // namespace upanel
