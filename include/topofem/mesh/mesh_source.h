#pragma once
// Mesh sources: the family of parts that create the coarse mesh of a scene
// (`set Source = box` in subsection Mesh). Each documents its boundary ids and
// attaches the manifolds that describe its curved boundaries.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <topofem/core/registry.h>

#include <map>

namespace topofem
{
  template <int dim>
  class MeshSource
  {
  public:
    virtual ~MeshSource() = default;

    // Reads the source's own subsection (prm is inside subsection "Mesh").
    virtual void
    parse_parameters(dealii::ParameterHandler &prm) = 0;

    // Creates the coarse mesh with boundary ids and manifolds.
    virtual void
    create_coarse_mesh(dealii::Triangulation<dim> &triangulation) const = 0;

    // True if the source attached curved manifolds (then the default mapping is
    // of higher order).
    virtual bool
    has_curved_boundaries() const
    {
      return false;
    }
  };

  template <int dim>
  using MeshSourceRegistry = Registry<MeshSource<dim>>;

  // Sets manifold ids for a curved domain: `interior` on all cells, the curved
  // boundaries' ids on their faces and edges, and flat on every other boundary
  // face (a transfinite interior manifold must not own boundary faces).
  // The caller attaches the manifold objects.
  template <int dim>
  void
  set_curved_manifold_ids(dealii::Triangulation<dim>                                      &triangulation,
                          dealii::types::manifold_id                                       interior,
                          const std::map<dealii::types::boundary_id, dealii::types::manifold_id> &curved);
} // namespace topofem

// Registers a mesh source class template for dim = 2 and 3.
#define TOPOFEM_REGISTER_MESH_SOURCE(Class, name, description)                                     \
  TOPOFEM_REGISTER(topofem::MeshSourceRegistry<2>, name, description,                              \
                   [] { return std::make_unique<Class<2>>(); }, &Class<2>::declare_parameters)      \
  TOPOFEM_REGISTER(topofem::MeshSourceRegistry<3>, name, description,                              \
                   [] { return std::make_unique<Class<3>>(); }, &Class<3>::declare_parameters)
