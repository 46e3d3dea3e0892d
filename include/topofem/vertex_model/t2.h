#pragma once
// T2 transitions (extrusion of a collapsing cell): a three-sided cell whose
// area falls below the threshold is removed and its three junctions merged
// into one, at the triangle's centre (on the sphere if constrained). Each of
// its three neighbours loses one side; the transition is skipped if a
// neighbour has only 3 sides (it would become a 2-gon), if two neighbours are
// the same cell, if a corner is not three-fold, or if the triangle touches
// the border (several T2s in one call may take sides of the same neighbour,
// down to 3). V - E + F is kept (V - 2, E - 3, F - 1); after the transitions
// of a call the invariants (Tissue::check_invariants: V - E + F = 2, >= 3
// sides, no inverted cell, junctions >= 3-fold) are checked, and a violation
// throws. The tissue is rebuilt from its polygons (T2s are rare), so cell and
// junction indices change; polarities follow their cells.

#include <topofem/vertex_model/tissue.h>

namespace topofem::vertex_model
{
  struct T2Parameters
  {
    double area_threshold = 0.01; // triangles with a smaller (fan) area are removed
  };

  // True if a three-sided cell of `network` at positions x is smaller than the threshold.
  bool
  needs_t2(const Network &network, const std::vector<Vec3> &x, const T2Parameters &parameters);

  // Performs the transitions on the tissue's current positions; `sphere_radius`
  // > 0 puts the merged junctions on that sphere. Returns the number performed.
  unsigned int
  perform_t2_transitions(Tissue &tissue, const T2Parameters &parameters, double sphere_radius);
} // namespace topofem::vertex_model
