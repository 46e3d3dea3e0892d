#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe.h>

#include <topofem/active_nematic/disclination_lines.h>
#include <topofem/active_nematic/q_tensor.h>

#include <algorithm>
#include <tuple>

namespace topofem
{
  using namespace dealii;

  namespace
  {
    // The director at the cell's vertex v: the eigenvector of the largest eigenvalue of Q.
    Tensor<1, 3>
    vertex_director(const FiniteElement<3> &fe, const std::vector<types::global_dof_index> &dofs,
                    const TrilinosWrappers::MPI::Vector &q, const unsigned int v)
    {
      std::array<double, nematic::n_components<3>()> coordinates;
      for (unsigned int a = 0; a < coordinates.size(); ++a)
        coordinates[a] = q[dofs[fe.component_to_system_index(a, v)]];
      const SymmetricTensor<2, 3> Q = symmetrize(nematic::tensor<3>(coordinates));
      return eigenvectors(Q)[0].second; // sorted by descending eigenvalue
    }

    // True if the director, carried around the face's vertices, comes back reversed.
    bool
    pierced(const FiniteElement<3> &fe, const std::vector<types::global_dof_index> &dofs,
            const TrilinosWrappers::MPI::Vector &q, const unsigned int face)
    {
      // A face's vertices are numbered lexicographically: 0, 1, 3, 2 is a loop.
      const unsigned int loop[4] = {0, 1, 3, 2};
      const Tensor<1, 3> start   = vertex_director(fe, dofs, q, GeometryInfo<3>::face_to_cell_vertices(face, loop[0]));
      Tensor<1, 3>       carried = start;
      for (unsigned int k = 1; k <= 4; ++k)
        {
          Tensor<1, 3> next = vertex_director(fe, dofs, q, GeometryInfo<3>::face_to_cell_vertices(face, loop[k % 4]));
          if (next * carried < 0)
            next = -next;
          carried = next;
        }
      // After the full loop `carried` sits on the start vertex again: it is +-start.
      return carried * start < 0;
    }

    // Whether this cell evaluates its face f, so that every face is counted once.
    bool
    evaluates_face(const DoFHandler<3>::active_cell_iterator &cell, const unsigned int f)
    {
      if (cell->face(f)->has_children())
        return false; // the finer neighbours evaluate the subfaces
      if (cell->at_boundary(f) && !cell->has_periodic_neighbor(f))
        return true;
      const bool periodic = cell->at_boundary(f);
      if (periodic ? cell->periodic_neighbor_is_coarser(f) : cell->neighbor_is_coarser(f))
        return true;
      const auto neighbor = periodic ? cell->periodic_neighbor(f) : cell->neighbor(f);
      return cell->id() < neighbor->id();
    }
  } // namespace

  std::vector<Point<3>>
  find_disclination_piercings(const DoFHandler<3> &dof_handler, const TrilinosWrappers::MPI::Vector &q,
                              const MPI_Comm communicator)
  {
    std::vector<Point<3>>                local;
    std::vector<types::global_dof_index> dofs(dof_handler.get_fe().n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (const unsigned int f : cell->face_indices())
            if (evaluates_face(cell, f) && pierced(cell->get_fe(), dofs, q, f))
              local.push_back(cell->face(f)->center());
        }
    std::vector<Point<3>> all;
    for (const auto &part : Utilities::MPI::all_gather(communicator, local))
      all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end(), [](const Point<3> &a, const Point<3> &b) {
      return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
    });
    return all;
  }
} // namespace topofem
