#include <deal.II/grid/grid_generator.h>

#include <topofem/core/input_error.h>
#include <topofem/mesh/mesh_source.h>

#include <cmath>

namespace topofem
{
  using namespace dealii;

  // A channel [0,L] x [0,H] (x [0,W] in 3D) with square coarse cells.
  // Boundary ids: 0 inlet (x = 0), 1 outlet (x = L), 2 bottom wall (y = 0),
  // 3 top wall (y = H), 4/5 at z = 0/W.
  template <int dim>
  class ChannelMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Channel");
      prm.declare_entry("Length", "4", Patterns::Double(0), "Length L along x.");
      prm.declare_entry("Height", "1", Patterns::Double(0), "Height H (wall distance, along y).");
      prm.declare_entry("Width", "1", Patterns::Double(0), "Width W along z (3D).");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Channel");
      extent = {prm.get_double("Length"), prm.get_double("Height"), prm.get_double("Width")};
      prm.leave_subsection();
      for (double e : extent)
        if (!(e > 0))
          throw InputError("Channel/Length", "length, height and width must be positive");
    }

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      Point<dim>                top;
      std::vector<unsigned int> cells(dim);
      for (unsigned int d = 0; d < dim; ++d)
        {
          top[d]   = extent[d];
          cells[d] = std::max(1, int(std::round(extent[d] / extent[1])));
        }
      GridGenerator::subdivided_hyper_rectangle(triangulation, cells, Point<dim>(), top, true);
    }

  private:
    std::vector<double> extent{4, 1, 1};
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::ChannelMesh, "channel",
                             "channel [0,L]x[0,H](x[0,W]) with square coarse cells; boundary "
                             "ids 0 inlet x=0, 1 outlet x=L, 2/3 walls y=0/H, 4/5 at z=0/W.")
