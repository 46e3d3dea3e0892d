#pragma once
// Point defects of a 2D nematic: cells around which the director angle
// theta = atan2(q_2, q_1) / 2 turns by a multiple of pi. The charge is the
// winding of the angle of (q_1, q_2) along the cell's vertices divided by
// 4 pi (+-1/2, +-1); the position is the zero of the bilinear interpolant of
// (q_1, q_2) in the cell (the centre if Newton's method does not find one).
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <filesystem>
#include <vector>

namespace topofem
{
  struct NematicDefectPoint
  {
    double x = 0, y = 0, charge = 0;
    double vx = 0, vy = 0; // velocity, from the matched defect of the previous step
  };

  // All defects on every process (sorted by position); q ghosted.
  std::vector<NematicDefectPoint>
  find_nematic_defects(const dealii::DoFHandler<2> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &q,
                       MPI_Comm communicator);

  // Flags (by active cell index) of the locally owned cells that hold a defect; q ghosted.
  std::vector<bool>
  nematic_defect_cells(const dealii::DoFHandler<2> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &q);

  // Distance of two points with the minimum-image convention along the
  // periodic directions (period[d] > 0).
  double
  periodic_distance(double x1, double y1, double x2, double y2, const std::array<double, 2> &period);

  // Velocities of `current` from `previous` (dt before): each defect is matched
  // to the nearest previous defect of the same charge, if that is closer than
  // max_distance; unmatched defects get zero velocity.
  void
  match_defects(std::vector<NematicDefectPoint> &current, const std::vector<NematicDefectPoint> &previous, double dt,
                double max_distance, const std::array<double, 2> &period);
} // namespace topofem
