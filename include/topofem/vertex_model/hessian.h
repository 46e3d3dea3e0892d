#pragma once
// A positive semi-definite approximation of the Hessian of the work function
// (work_function.h), for the linearly implicit integrator (integrators.h):
//
//   H~ = sum_cells [ K gA gA^T + Gamma gL gL^T ] + sum_corners t_k (1/l_k)(I - e_k e_k^T)
//
// with gA = dA_a/dX and gL = dL_a/dX the exact gradients of the cell's area
// and perimeter (including the centre's dependence on every junction), and
// t_k = max(0, Gamma L_a + w_k Lambda) the tension of the bond of corner k
// (w_k = 1/2 for an interior bond, seen from both cells; 1 at a border). The
// exact Hessian has in addition K (A - A0) d^2A/dX^2, which is indefinite; it
// is left out (Gauss–Newton), and so are negative tensions (their curvature
// is negative) and the lumen term (treated explicitly).
// The stiff modes of the tissue (area and bond modes) are those of H~.
//
// With the sphere constraint each block (m, n) is projected on the tangent
// planes, P_m H_mn P_n, P_m = I - X^_m X^_m^T, and written in tangent bases
// (2 unknowns per junction).

#include <topofem/vertex_model/tissue.h>
#include <topofem/vertex_model/work_function.h>

#include <vector>

namespace topofem::vertex_model
{
  struct HessianEntry
  {
    unsigned int row, column; // scalar indices d m + i
    double       value;
  };

  // Orthonormal axes per junction: on the sphere the two tangent directions
  // (dimension 2; axis[2] is the normal, not used), otherwise x, y, z.
  struct JunctionBasis
  {
    unsigned int dimension = 3;
    Vec3         axis[3];
  };
  void
  tangent_bases(const std::vector<Vec3> &x, bool on_sphere, std::vector<JunctionBasis> &bases);

  // Appends the lower triangle (row >= column) of scale * H~ to `entries` in
  // the junction bases B (block (m, n) is B_m^T H~_mn B_n; on the sphere this
  // is the projected P H~ P in the tangent planes), unsorted, with repeated
  // indices (to be summed). For a given network the entries come in the same
  // order with the same indices (zero-length or tension-free bonds add zeros).
  void
  gauss_newton_hessian(const Network                    &network,
                       const std::vector<Vec3>          &x,
                       const MechanicalParameters       &parameters,
                       const std::vector<JunctionBasis> &bases,
                       double                            scale,
                       std::vector<HessianEntry>        &entries);
} // namespace topofem::vertex_model
