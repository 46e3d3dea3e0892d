// Scattered-data interpolation of meshfree frames (MeshfreeFunction, moving
// least squares of degree 2): quadratic fields on random particles are
// reproduced to round-off; TopoSPAM's t = 0 frames (periodic [0,10)^2) give
// the stated initial polarity at random points, boundaries included, with an
// error falling at the method's third order from Gd = 36 to 54 (at least 2.5
// is asserted); interpolated onto a Q2 FE space (VectorTools::interpolate, the
// start of a FEM run from a snapshot) the nodal error is the same.

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/compare/meshfree_function.h>
#include <topofem/compare/readers.h>

#include "check.h"

#include <random>

using namespace dealii;
using namespace topofem::compare;
using namespace compare_test;
namespace fs = std::filesystem;

namespace
{
  Tensor<1, 2>
  initial_polarity(const Point<2> &p)
  {
    const double phi = M_PI / 2 * (std::cos(2 * M_PI * p[0] / 10) - std::sin(2 * M_PI * p[1] / 10));
    return Tensor<1, 2>({std::sin(phi), std::cos(phi)});
  }

  double
  max_error(const Function<2> &f, unsigned int n)
  {
    std::mt19937                     random(5);
    std::uniform_real_distribution<> u(0, 10);
    double                           e = 0;
    Vector<double>                   v(2);
    for (unsigned int k = 0; k < n; ++k)
      {
        const Point<2> x(u(random), u(random));
        f.vector_value(x, v);
        const Tensor<1, 2> p = initial_polarity(x);
        e                    = std::max({e, std::abs(v[0] - p[0]), std::abs(v[1] - p[1])});
      }
    return e;
  }
} // namespace

int
main()
{
  // Quadratics on 500 random particles in the unit square.
  {
    std::mt19937                     random(3);
    std::uniform_real_distribution<> u(0, 1);
    ParticleData                     frame;
    frame.source = "random particles";
    PointField f;
    f.n_components = 2;
    auto q1 = [](double x, double y) { return 1 + 2 * x - y + 3 * x * x - x * y + 0.5 * y * y; };
    auto q2 = [](double x, double y) { return -x * x + 4 * x * y - 2; };
    for (unsigned int i = 0; i < 500; ++i)
      {
        const double x = u(random), y = u(random);
        frame.points.emplace_back(x, y, 0);
        f.values.push_back(q1(x, y));
        f.values.push_back(q2(x, y));
      }
    frame.fields["q"] = f;
    const MeshfreeFunction<2> mls(frame, "q", 2, BoundingBox<2>({Point<2>(), Point<2>(1, 1)}), {false, false});
    double                    error = 0;
    Vector<double>            v(2);
    for (unsigned int k = 0; k < 300; ++k)
      {
        const double x = u(random), y = u(random);
        mls.vector_value(Point<2>(x, y), v);
        error = std::max({error, std::abs(v[0] - q1(x, y)), std::abs(v[1] - q2(x, y))});
      }
    check(error < 1e-10, "quadratic fields from 500 random particles: max error " + std::to_string(error));
  }

  // TopoSPAM's initial frames, doubly periodic.
  const fs::path root = fs::path(TOPOFEM_SOURCE_DIR) / "../shared/reference/topospam/active_fluid_2d";
  const BoundingBox<2> box({Point<2>(), Point<2>(10, 10)});
  const ParticleData   gd36 = read_meshfree(root / "M1_Gd36/Polar_0.pvtp"), gd54 = read_meshfree(root / "M1_Gd54/Polar_0.pvtp");
  const MeshfreeFunction<2> f36(gd36, "00-Polarization", 2, box, {true, true}), f54(gd54, "00-Polarization", 2, box, {true, true});
  const double e36 = max_error(f36, 3000), e54 = max_error(f54, 3000);
  const double order = std::log(e36 / e54) / std::log(54.0 / 36.0);
  check(order >= 2.5 && e54 < 1e-2, "TopoSPAM t = 0 frames at 3000 random points: max error " + std::to_string(e36) +
                                      " (Gd 36), " + std::to_string(e54) + " (Gd 54): order " + std::to_string(order));

  // Onto Q2 on TopoFEM's 16^2 mesh of the periodic scene.
  Triangulation<2> tria;
  GridGenerator::subdivided_hyper_rectangle(tria, {16, 16}, Point<2>(), Point<2>(10, 10));
  const FESystem<2> fe(FE_Q<2>(2), 2);
  DoFHandler<2>     dof(tria);
  dof.distribute_dofs(fe);
  Vector<double> p(dof.n_dofs());
  VectorTools::interpolate(dof, f54, p);
  std::vector<Point<2>> support(dof.n_dofs());
  DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof, support);
  double                               nodal = 0;
  std::vector<types::global_dof_index> ids(fe.n_dofs_per_cell());
  for (const auto &cell : dof.active_cell_iterators())
    {
      cell->get_dof_indices(ids);
      for (unsigned int k = 0; k < ids.size(); ++k)
        nodal = std::max(nodal, std::abs(p[ids[k]] - initial_polarity(support[ids[k]])[fe.system_to_component_index(k).first]));
    }
  check(nodal <= 1.5 * e54, "Gd 54 frame interpolated onto Q2 (16^2 cells): max nodal error " + std::to_string(nodal));

  std::cout << (failures == 0 ? "all passed" : std::to_string(failures) + " failed") << std::endl;
  return failures == 0 ? 0 : 1;
}
