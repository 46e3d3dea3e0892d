#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold_lib.h>

#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/mesh/mesh_source.h>

namespace topofem
{
  using namespace dealii;

  // A circular cylinder along z, 0 <= z <= height: the balanced disk extruded.
  // Boundary ids: 0 lateral, 1 bottom (z = 0), 2 top (z = height).
  template <int dim>
  class CylinderMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Cylinder");
      prm.declare_entry("Radius", "1", Patterns::Double(0), "Radius.");
      prm.declare_entry("Height", "1", Patterns::Double(0), "Height (along z).");
      prm.declare_entry("Axis position", "0, 0", Patterns::List(Patterns::Double(), 2, 2),
                        "x, y of the axis.");
      prm.declare_entry("Layers", "2", Patterns::Integer(1), "Coarse cell layers along z.");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      if (dim != 3)
        throw InputError("Mesh/Source", "'cylinder' is a 3D domain; in 2D use 'disk' or 'box'");
      prm.enter_subsection("Cylinder");
      radius = prm.get_double("Radius");
      height = prm.get_double("Height");
      axis   = parse_point<2>("Cylinder/Axis position", prm.get("Axis position"));
      layers = prm.get_integer("Layers");
      prm.leave_subsection();
      if (!(radius > 0 && height > 0))
        throw InputError("Cylinder/Radius", "radius and height must be positive");
    }

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      if constexpr (dim == 3)
        {
          Triangulation<2> disk;
          GridGenerator::hyper_ball_balanced(disk, axis, radius);
          GridGenerator::extrude_triangulation(disk, layers + 1, height, triangulation);
          for (const auto &cell : triangulation.active_cell_iterators())
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                {
                  const double z = face->center()[2];
                  face->set_boundary_id(z < 1e-8 * height ? 1 : z > (1 - 1e-8) * height ? 2 : 0);
                }
          // Only the lateral surface (and the rims of the caps) is curved. The
          // radial edges of the caps keep their default boundary id 0, so
          // deal.II's set_all_manifold_ids_on_boundary(0, ...) would put them
          // on the cylinder too (an edge through the axis then refines to a
          // point off the axis and the mesh loses its symmetry about it);
          // set_curved_manifold_ids marks faces and their edges by the face's
          // id. A transfinite interior manifold fails here (deal.II 9.4 cannot
          // invert it for the extruded disk), so interior cells stay flat; the
          // mapping still follows the wall.
          set_curved_manifold_ids(triangulation, numbers::flat_manifold_id, {{0, 0}});
          triangulation.set_manifold(0, CylindricalManifold<3>(Tensor<1, 3>({0., 0., 1.}),
                                                               Point<3>(axis[0], axis[1], 0.)));
        }
      else
        (void)triangulation;
    }

    bool
    has_curved_boundaries() const override
    {
      return true;
    }

  private:
    double       radius = 1, height = 1;
    Point<2>     axis;
    unsigned int layers = 2;
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::CylinderMesh, "cylinder",
                             "3D circular cylinder along z (0 <= z <= height) with a curved "
                             "lateral boundary; boundary ids 0 lateral, 1 bottom, 2 top. "
                             "Parameters in subsection 'Cylinder'.")
