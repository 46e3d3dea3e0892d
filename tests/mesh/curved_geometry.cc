// Curved boundaries keep their geometry under refinement: the measured volume
// of each curved domain (built-in sources and the gmsh meshes of meshes/, with
// manifolds set from the scene syntax) converges to the exact value with a Q2
// mapping, at least like h^3, and is within 1e-5 relative at the finest level;
// the mapped cells stay valid (Jacobian determinant > 0 at every quadrature
// point) on every level.
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <topofem/mesh/mesh.h>

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace topofem;

// Relative volume error; `valid` is cleared if a mapped cell folds.
template <int dim>
double
volume_error(const std::string &source, const std::string &settings, const double exact,
             const unsigned int refinement, bool &valid)
{
  ParameterHandler prm;
  Mesh<dim>::declare_parameters(prm);
  prm.parse_input_from_string("subsection Mesh\n set Source = " + source +
                              "\n set Initial global refinement = " + std::to_string(refinement) + "\n" +
                              settings + "\nend\n");
  Mesh<dim> mesh;
  mesh.parse_parameters(prm);
  parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
  mesh.create(tria);
  const MappingQ<dim>  mapping(2);
  const FE_Nothing<dim> fe;
  const QGauss<dim>    quadrature(3);
  FEValues<dim>        values(mapping, fe, quadrature, update_JxW_values);
  double               volume = 0;
  for (const auto &cell : tria.active_cell_iterators())
    {
      values.reinit(cell);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          volume += values.JxW(q);
          if (!(values.JxW(q) > 0))
            valid = false;
        }
    }
  return std::abs(volume - exact) / exact;
}

template <int dim>
int
check(const std::string &name, const std::string &source, const std::string &settings, const double exact,
      const unsigned int coarse)
{
  bool         valid = true;
  const double e0    = volume_error<dim>(source, settings, exact, coarse, valid);
  const double e1    = volume_error<dim>(source, settings, exact, coarse + 1, valid);
  const double e2    = volume_error<dim>(source, settings, exact, coarse + 2, valid);
  const double rate  = std::log2(e1 / e2);
  const bool   ok    = valid && e2 < 1e-5 && (e2 < 1e-12 || rate > 3);
  std::cout << name << ": relative volume errors " << e0 << ", " << e1 << ", " << e2 << " (rate " << rate
            << ")" << (valid ? "" : ", folded cells") << (ok ? "" : "  FAILED") << std::endl;
  return ok ? 0 : 1;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string meshes = TOPOFEM_SOURCE_DIR "/meshes/";
  int               failures = 0;
  failures += check<2>("disk", "disk", "", M_PI, 1);
  failures += check<2>("annulus", "annulus", "", M_PI * (1 - 0.25), 1);
  failures += check<3>("ball", "disk", "", 4 * M_PI / 3, 0);
  failures += check<3>("cylinder", "cylinder", "subsection Cylinder\n set Height = 2\n end", 2 * M_PI, 0);
  failures += check<2>("gmsh disk", "gmsh",
                       "set Curved boundaries = 1: sphere 0 0\n subsection Gmsh\n set File name = " + meshes +
                         "disk.geo\n end",
                       M_PI, 0);
  failures += check<2>("gmsh annulus", "gmsh",
                       "set Curved boundaries = 1: sphere 0 0; 2: sphere 0 0\n subsection Gmsh\n set File name = " +
                         meshes + "annulus.geo\n end",
                       M_PI * 0.75, 0);
  failures += check<2>("gmsh channel with obstacle", "gmsh",
                       "set Curved boundaries = 4: sphere 1 0.5\n subsection Gmsh\n set File name = " + meshes +
                         "channel_with_obstacle.geo\n end",
                       4 - M_PI * 0.04, 0);
  failures += check<3>("gmsh hex cylinder", "gmsh",
                       "set Curved boundaries = 1: cylinder 0 0 1 0 0 0\n subsection Gmsh\n set File name = " +
                         meshes + "cylinder.geo\n end",
                       2 * M_PI, 0);
  std::cout << (failures ? "FAILED" : "all curved domains keep their geometry") << std::endl;
  return failures ? 1 : 0;
}
