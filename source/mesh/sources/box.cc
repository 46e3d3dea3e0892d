#include <deal.II/grid/grid_generator.h>

#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/mesh/mesh_source.h>

namespace topofem
{
  using namespace dealii;

  // An axis-parallel box. Boundary ids: 0/1 at x = min/max, 2/3 at y, 4/5 at z.
  template <int dim>
  class BoxMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Box");
      prm.declare_entry("Lower corner", "0, 0, 0", Patterns::List(Patterns::Double(), 2, 3),
                        "Lower corner (x, y[, z]); only the first 'Dimension' numbers are used.");
      prm.declare_entry("Upper corner", "1, 1, 1", Patterns::List(Patterns::Double(), 2, 3),
                        "Upper corner (x, y[, z]).");
      prm.declare_entry("Subdivisions", "1, 1, 1", Patterns::List(Patterns::Integer(1), 2, 3),
                        "Coarse cells per direction (before global refinement); choose them "
                        "so that the coarse cells are close to square.");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Box");
      const auto lower = Utilities::string_to_double(Utilities::split_string_list(prm.get("Lower corner")));
      const auto upper = Utilities::string_to_double(Utilities::split_string_list(prm.get("Upper corner")));
      const auto cells = Utilities::string_to_int(Utilities::split_string_list(prm.get("Subdivisions")));
      prm.leave_subsection();
      if (lower.size() < dim || upper.size() < dim || cells.size() < dim)
        throw InputError("Box/Lower corner", "corners and subdivisions need " + std::to_string(dim) +
                                                " numbers each in " + std::to_string(dim) + "D");
      for (unsigned int d = 0; d < dim; ++d)
        {
          p1[d] = lower[d];
          p2[d] = upper[d];
          if (!(p2[d] > p1[d]))
            throw InputError("Box/Upper corner", "the upper corner must exceed the lower one in every coordinate");
          subdivisions.push_back(cells[d]);
        }
    }

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      GridGenerator::subdivided_hyper_rectangle(triangulation, subdivisions, p1, p2, true);
    }

  private:
    Point<dim>                p1, p2;
    std::vector<unsigned int> subdivisions;
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::BoxMesh, "box",
                             "axis-parallel box; boundary ids 0/1 at x min/max, 2/3 at y, 4/5 at z.")
