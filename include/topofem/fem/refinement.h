#pragma once
// Marks cells (by active cell index) and their face neighbours (periodic ones
// included, and the active children of a refined neighbour) for refinement,
// clearing their coarsening flags: defect cores stay at the finest level.
#include <deal.II/distributed/tria.h>

#include <vector>

namespace topofem
{
  template <int dim>
  void
  refine_marked_cells_and_neighbours(dealii::parallel::distributed::Triangulation<dim> &triangulation,
                                     const std::vector<bool>                           &marked);

  // Clears refinement flags of cells at the maximum level and coarsening flags
  // of cells at the minimum level.
  template <int dim>
  void
  clamp_refinement_flags(dealii::parallel::distributed::Triangulation<dim> &triangulation, unsigned int minimum_level,
                         unsigned int maximum_level);
} // namespace topofem
