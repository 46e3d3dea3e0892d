#include <topofem/fem/refinement.h>

namespace topofem
{
  using namespace dealii;

  template <int dim>
  void
  refine_marked_cells_and_neighbours(parallel::distributed::Triangulation<dim> &triangulation,
                                     const std::vector<bool>                   &marked)
  {
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && marked[cell->active_cell_index()])
        {
          std::vector<typename Triangulation<dim>::active_cell_iterator> near{cell};
          for (const unsigned int f : cell->face_indices())
            if (!cell->at_boundary(f) || cell->has_periodic_neighbor(f))
              {
                const auto neighbor = cell->neighbor_or_periodic_neighbor(f);
                if (neighbor->is_active())
                  near.push_back(neighbor);
                else
                  for (unsigned int c = 0; c < neighbor->n_children(); ++c)
                    if (neighbor->child(c)->is_active())
                      near.push_back(neighbor->child(c));
              }
          for (const auto &c : near)
            if (c->is_locally_owned())
              {
                c->clear_coarsen_flag();
                c->set_refine_flag();
              }
        }
  }

  template <int dim>
  void
  clamp_refinement_flags(parallel::distributed::Triangulation<dim> &triangulation, const unsigned int minimum_level,
                         const unsigned int maximum_level)
  {
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          if (cell->level() >= int(maximum_level))
            cell->clear_refine_flag();
          if (cell->level() <= int(minimum_level))
            cell->clear_coarsen_flag();
        }
  }

  template void
  clamp_refinement_flags(parallel::distributed::Triangulation<2> &, unsigned int, unsigned int);
  template void
  clamp_refinement_flags(parallel::distributed::Triangulation<3> &, unsigned int, unsigned int);
  template void
  refine_marked_cells_and_neighbours(parallel::distributed::Triangulation<2> &, const std::vector<bool> &);
  template void
  refine_marked_cells_and_neighbours(parallel::distributed::Triangulation<3> &, const std::vector<bool> &);
} // namespace topofem
