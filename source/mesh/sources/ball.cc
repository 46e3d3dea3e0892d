#include <deal.II/grid/grid_generator.h>

#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/mesh/mesh_source.h>

namespace topofem
{
  using namespace dealii;

  // A disk (2D) or ball (3D). Boundary id 0. deal.II's balanced ball attaches a
  // spherical manifold to the boundary and transfinite interpolation inside.
  template <int dim>
  class BallMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Disk");
      prm.declare_entry("Center", "0, 0, 0", Patterns::List(Patterns::Double(), 2, 3),
                        "Center (x, y[, z]).");
      prm.declare_entry("Radius", "1", Patterns::Double(0, Patterns::Double::max_double_value),
                        "Radius.");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Disk");
      const auto c = Utilities::string_to_double(Utilities::split_string_list(prm.get("Center")));
      radius       = prm.get_double("Radius");
      prm.leave_subsection();
      if (c.size() < dim)
        throw InputError("Disk/Center", "the center needs " + std::to_string(dim) + " coordinates");
      for (unsigned int d = 0; d < dim; ++d)
        center[d] = c[d];
      if (!(radius > 0))
        throw InputError("Disk/Radius", "the radius must be positive");
    }

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      GridGenerator::hyper_ball_balanced(triangulation, center, radius);
    }

    bool
    has_curved_boundaries() const override
    {
      return true;
    }

  private:
    Point<dim> center;
    double     radius = 1;
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::BallMesh, "disk",
                             "disk (2D) or ball (3D) with a curved boundary; boundary id 0. "
                             "Parameters in subsection 'Disk'.")
