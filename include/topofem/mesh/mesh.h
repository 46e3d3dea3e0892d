#pragma once
// The mesh of a scene (subsection "Mesh"): a registered source creates the coarse
// mesh; curved boundaries get manifolds (by boundary id) so that refinement
// keeps the geometry; periodic boundary pairs are joined; the mapping degree is
// chosen. Works on distributed (p4est) triangulations.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>

#include <topofem/mesh/mesh_source.h>

#include <memory>
#include <vector>

namespace topofem
{
  // The smoothing of adaptive meshes: the level difference at vertices only
  // (p4est balances it consistently). deal.II's island rules
  // (smoothing_on_refinement/coarsening) act on each process's view of the mesh
  // and drop different flags on different numbers of processes (deal.II issue
  // #1655, ASPECT PR #3556), so 1 and 2 processes would refine differently.
  template <int dim>
  typename dealii::Triangulation<dim>::MeshSmoothing
  parallel_consistent_smoothing()
  {
    return dealii::Triangulation<dim>::limit_level_difference_at_vertices;
  }

  struct PeriodicPair
  {
    unsigned int boundary_1, boundary_2, direction;
  };

  template <int dim>
  class Mesh
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    // Reads subsection "Mesh" (prm at the top level).
    void
    parse_parameters(dealii::ParameterHandler &prm);

    // Builds the coarse mesh, manifolds and periodicity, then refines globally
    // by "Initial global refinement".
    void
    create(dealii::parallel::distributed::Triangulation<dim> &triangulation) const;
    // The same without the global refinement (the mesh a checkpoint's refinement is loaded onto).
    void
    create_coarse(dealii::parallel::distributed::Triangulation<dim> &triangulation) const;

    const std::vector<PeriodicPair> &
    periodic_pairs() const
    {
      return periodic;
    }

    // Polynomial degree of the mapping: "Mapping degree", or with 0 (auto) the
    // given FE degree on curved domains and 1 otherwise.
    unsigned int
    mapping_degree(unsigned int fe_degree) const;

    unsigned int
    initial_refinement() const
    {
      return initial_global_refinement;
    }

    std::string
    description() const
    {
      return source_name;
    }

  private:
    struct CurvedBoundary
    {
      unsigned int        boundary_id;
      std::string         kind; // "sphere" or "cylinder"
      std::vector<double> data; // center (sphere), or axis + point (cylinder)
    };

    void
    attach_curved_boundaries(dealii::Triangulation<dim> &triangulation) const;

    std::string                          source_name;
    std::unique_ptr<MeshSource<dim>>     source;
    unsigned int                         initial_global_refinement = 0;
    unsigned int                         requested_mapping_degree  = 0;
    std::vector<CurvedBoundary>          curved;
    std::vector<PeriodicPair>            periodic;
  };
} // namespace topofem
