#include <deal.II/grid/grid_generator.h>

#include <topofem/mesh/mesh_source.h>

namespace topofem
{
  using namespace dealii;

  // The L-shaped domain (-1,1)^2 minus [0,1)x(-1,0]: the re-entrant corner is
  // at the origin and the fluid fills the angles 0..3pi/2. In 3D the L is
  // extruded to 0 <= z <= 1. Boundary id 0 everywhere.
  template <int dim>
  class LShapeMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &)
    {}

    void
    parse_parameters(ParameterHandler &) override
    {}

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      Triangulation<2> l_shape;
      GridGenerator::subdivided_hyper_L(l_shape, {2, 2}, Point<2>(-1, -1), Point<2>(1, 1), {-1, 1});
      if constexpr (dim == 2)
        triangulation.copy_triangulation(l_shape);
      else
        GridGenerator::extrude_triangulation(l_shape, 3, 1.0, triangulation);
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            face->set_boundary_id(0);
    }
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::LShapeMesh, "L-shape",
                             "(-1,1)^2 minus [0,1)x(-1,0] with the re-entrant corner at the "
                             "origin (extruded to 0 <= z <= 1 in 3D); boundary id 0.")
