#pragma once
// The work function of the vertex model (physics.md §2) and its exact gradient.
//
//   W = sum_cells [ K/2 (A - A0)^2 + Gamma/2 L^2 ] + Lambda sum_bonds l_b
//       + K_V/2 (V - V0)^2                               (lumen term, optional)
//
// Definitions (the gradient is exact for exactly these):
// - cell centre c_a = (1/M_a) sum_i X_i, the mean of its M_a junctions;
// - cell area A_a = sum_i |(X_i - c_a) x (X_{i+1} - c_a)| / 2, the area of the
//   fan of triangles from c_a to each bond, in 3D (not projected);
// - perimeter L_a = sum_i |X_{i+1} - X_i|; bond length l_b = |X_v1 - X_v0|;
// - enclosed volume V = (1/6) sum_a sum_i det(c_a, X_i, X_{i+1}) (the same fans,
//   as cones from the origin; only used by the lumen term).
// The dependence of c_a on every junction of the cell is part of the gradient.
// W is invariant under rigid motions, so the passive forces -dW/dX have zero net
// force and zero net torque (to round-off; tested).

#include <topofem/vertex_model/tissue.h>
#include <topofem/vertex_model/vec3.h>

#include <vector>

namespace topofem::vertex_model
{
  // How a cell's area A is measured (both with exact gradients):
  // - fan: sum_i |(X_i - c) x (X_{i+1} - c)|/2, the unsigned fan triangles
  //   around the junction mean c (the default);
  // - polygon: |sum_i (X_i - c) x (X_{i+1} - c)|/2 = |(1/2) sum_i X_i x X_{i+1}|,
  //   the length of the vector area (the shoelace area of a planar cell).
  // They agree for planar star-shaped cells. The fan area has a kink where c
  // sees a bond edge-on (a fan triangle of zero area): a non-star-shaped cell
  // above its preferred area is pulled into that kink and a relaxation stalls
  // there; the polygon area is smooth wherever the vector area is not zero.
  enum class CellArea
  {
    fan,
    polygon
  };

  struct MechanicalParameters
  {
    CellArea cell_area = CellArea::fan;
    double area_stiffness      = 1.0; // K
    double preferred_area      = 1.0; // A0
    double bond_tension        = 0.0; // Lambda, per bond
    double perimeter_stiffness = 0.0; // Gamma
    double lumen_stiffness     = 0.0; // K_V (0: no lumen term)
    double lumen_volume        = 0.0; // V0
  };

  // Per-cell geometry of one configuration.
  struct CellGeometry
  {
    std::vector<double> area, perimeter;
    std::vector<Vec3>   centre;      // mean of the cell's junctions
    std::vector<Vec3>   vector_area; // sum of the fan triangles' vector areas
    double              volume = 0;  // enclosed volume (compute_geometry; work_function only with a lumen term)
  };

  // Fills `geometry` for the positions x.
  void
  compute_geometry(const Network &network, const std::vector<Vec3> &x, CellGeometry &geometry,
                   CellArea cell_area = CellArea::fan);

  // Returns W; if gradient is given, sets (*gradient)[m] = dW/dX_m. If
  // geometry is given, it is filled as by compute_geometry.
  double
  work_function(const Network              &network,
                const std::vector<Vec3>    &x,
                const MechanicalParameters &parameters,
                std::vector<Vec3>          *gradient = nullptr,
                CellGeometry               *geometry = nullptr);
} // namespace topofem::vertex_model
