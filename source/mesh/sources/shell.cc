#include <deal.II/grid/grid_generator.h>

#include <topofem/core/input_error.h>
#include <topofem/mesh/mesh_source.h>

namespace topofem
{
  using namespace dealii;

  // An annulus (2D) or spherical shell (3D) about the origin. Boundary ids:
  // 0 inner, 1 outer; the spherical manifold is attached everywhere.
  template <int dim>
  class ShellMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Annulus");
      prm.declare_entry("Inner radius", "0.5", Patterns::Double(0), "Inner radius.");
      prm.declare_entry("Outer radius", "1", Patterns::Double(0), "Outer radius.");
      prm.declare_entry("Cells around", "0", Patterns::Integer(0),
                        "Coarse cells around the annulus (2D; 0 chooses cells of aspect "
                        "ratio about one). In 3D: 0, 6, 12, 24, 48 or 96.");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Annulus");
      inner   = prm.get_double("Inner radius");
      outer   = prm.get_double("Outer radius");
      n_cells = prm.get_integer("Cells around");
      prm.leave_subsection();
      if (!(inner > 0 && outer > inner))
        throw InputError("Annulus/Outer radius", "need 0 < inner radius < outer radius");
    }

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      GridGenerator::hyper_shell(triangulation, Point<dim>(), inner, outer, n_cells, true);
    }

    bool
    has_curved_boundaries() const override
    {
      return true;
    }

  private:
    double       inner = 0.5, outer = 1;
    unsigned int n_cells = 0;
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::ShellMesh, "annulus",
                             "annulus (2D) or spherical shell (3D) about the origin; boundary "
                             "ids 0 inner, 1 outer. Parameters in subsection 'Annulus'.")
