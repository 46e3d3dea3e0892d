#pragma once
// Per-frame analysis of a vertex-model state.
//
// - Rigid-rotation angular velocity Omega: the least-squares fit of v_m = Omega x X_m
//   about the origin (the sphere's centre), i.e.
//   sum_m (|X_m|^2 I - X_m X_m^T) Omega = sum_m X_m x v_m.
// - Rotational order parameter: |sum_a n_a x p_a| / Nc (n_a the cell normal);
//   pi/4 for the axisymmetric field p = e_phi, 0 for a random one.
// - Polarity order: mean over interior bonds of p_a . p_b (1: all neighbours aligned).
// - Polarity defects: winding number of p around each junction (cells in
//   order around it, p projected on the junction's tangent plane); the number of
//   junctions with non-zero winding and the sum of windings (2 on a sphere
//   when no p vanishes, Poincaré–Hopf).
// - Shape index P/sqrt(A): mean and standard deviation over cells.

#include <topofem/vertex_model/dynamics.h>

namespace topofem::vertex_model
{
  // The least-squares Omega of v_m = Omega x (X_m - centre) (zero if the fit is singular).
  Vec3
  rigid_rotation(const std::vector<Vec3> &x, const std::vector<Vec3> &v, const Vec3 &centre = Vec3{});

  struct FrameAnalysis
  {
    Vec3         omega;
    double       rotational_order = 0, polarity_order = 0;
    unsigned int n_defects = 0;
    int          total_winding    = 0;
    double       shape_index_mean = 0, shape_index_std = 0;
  };

  // `tissue` supplies the order of cells around junctions; x, p, v are the
  // state and velocities, g the geometry at x.
  FrameAnalysis
  analyse_frame(const Tissue             &tissue,
                const Dynamics           &dynamics,
                const State              &state,
                const std::vector<Vec3>  &velocity,
                const CellGeometry       &g);
} // namespace topofem::vertex_model
