#pragma once
// T1 transitions (neighbour exchanges) on the tissue's Surface_mesh through
// CGAL Euler operations: a bond shorter than the cutoff between junctions a and
// b (cells c1, c2 on its sides, c_a and c_b the third cells at a and b) is
// collapsed (Euler::join_vertex) and the four-fold junction split again
// (Euler::split_vertex) so that the new bond separates c1 from c2 and joins c_a
// and c_b. The new bond is centred on the old one, perpendicular to it in the
// tangent plane, of the opening length. A bond is skipped if a cell would fall
// below 3 sides, if it touches the border or a junction that is not three-fold,
// or if c_a and c_b are already neighbours. A transition that would fold one
// of the four cells (a fan triangle turning clockwise; with the polygon area,
// the vector area turning inward) is undone. Each
// transition keeps V - E + F and three-fold junctions by construction; after
// the transitions of a call the invariants (Tissue::check_invariants: V - E + F
// = 2, >= 3 sides, no inverted cell) are checked over the whole tissue, and a
// violation throws.

#include <topofem/vertex_model/tissue.h>
#include <topofem/vertex_model/work_function.h>

namespace topofem::vertex_model
{
  struct T1Parameters
  {
    double cutoff  = 0.04;  // bonds shorter than this are exchanged
    double opening = 0.045; // length of the new bond (> cutoff)
    // The fold test after a transition, in the sense of W's area
    // (work_function.h): fan, every fan triangle upright; polygon, the vector
    // area outward (non-convex cells allowed).
    CellArea cell_area = CellArea::fan;
  };

  // True if any bond of `network` at positions x is shorter than the cutoff
  // (cheap test on the flat arrays before touching the mesh).
  bool
  needs_t1(const Network &network, const std::vector<Vec3> &x, const T1Parameters &parameters);

  // Performs the transitions on the tissue's current positions; `sphere_radius`
  // > 0 puts the new junctions on that sphere. Returns the number performed.
  unsigned int
  perform_t1_transitions(Tissue &tissue, const T1Parameters &parameters, double sphere_radius);
} // namespace topofem::vertex_model
