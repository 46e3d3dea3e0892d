// The gradient of E = sum k/2 (l - l0)^2 is exact: it matches central finite
// differences to O(h^2) (h = 1e-6: agreement to ~1e-8 relative), and internal
// forces carry no net force and no net torque (so pinning rigid modes removes
// only round-off). The rigid-mode projection is an exact projection.
#include <topofem/spring_lattice/energy.h>

#include "model_driver.h"
#include "test_tools.h"

#include <random>

using namespace lattice_test;

int
main()
{
  dealii::ParameterHandler prm;
  SpringLatticeModel::declare_parameters(prm);
  prm.parse_input_from_string("subsection Spring lattice\nsubsection Lattice\nset Spacing = 0.25\n"
                              "set Node placement = poisson disk\nend\nend\n");
  SpringLatticeModel model(3);
  model.parse_parameters(prm);
  Lattice lattice = model.build_lattice();
  std::mt19937                           rng(4);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Spring &s : lattice.springs)
    s.rest_length *= 1. + 4. * u(rng), s.stiffness = 1. + 10. * std::abs(u(rng));
  std::vector<double> x = flatten(lattice.reference);
  for (double &v : x)
    v += u(rng);
  SpringEnergy        energy(lattice, false);
  std::vector<double> g, dummy;
  energy.value_and_gradient(x, g);
  double err = 0., scale = 0.;
  const double h = 1e-6;
  for (std::size_t i = 0; i < x.size(); ++i)
    {
      std::vector<double> xp = x, xm = x;
      xp[i] += h, xm[i] -= h;
      const double fd = (energy.value_and_gradient(xp, dummy) - energy.value_and_gradient(xm, dummy)) / (2 * h);
      err   = std::max(err, std::abs(fd - g[i]));
      scale = std::max(scale, std::abs(g[i]));
    }
  check_below("max |grad - central difference| / max |grad|", err / scale, 1e-7);

  Vec3 net_force, net_torque;
  for (std::size_t i = 0; i < x.size() / 3; ++i)
    {
      const Vec3 f{{g[3 * i], g[3 * i + 1], g[3 * i + 2]}}, r{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}};
      net_force += f;
      net_torque += dealii::cross_product_3d(r, f);
    }
  check_below("|net internal force| / max |grad|", net_force.norm() / scale, 1e-13);
  check_below("|net internal torque| / max |grad|", net_torque.norm() / scale, 1e-13);

  // Projection: idempotent, and it removes a pure rigid motion entirely.
  std::vector<double> v(x.size());
  const Vec3          w{{0.3, -0.2, 0.5}}, c{{1., 2., 3.}};
  for (std::size_t i = 0; i < x.size() / 3; ++i)
    {
      const Vec3 r{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}};
      const Vec3 rigid = c + dealii::cross_product_3d(w, r);
      for (unsigned d = 0; d < 3; ++d)
        v[3 * i + d] = rigid[d];
    }
  project_out_rigid_motion(x, v);
  check_below("rigid motion after projection", max_nodal_norm(v), 1e-10);
  std::vector<double> p = g;
  project_out_rigid_motion(x, p);
  std::vector<double> pp = p;
  project_out_rigid_motion(x, pp);
  double diff = 0.;
  for (std::size_t i = 0; i < p.size(); ++i)
    diff = std::max(diff, std::abs(pp[i] - p[i]));
  check_below("projection is idempotent", diff / scale, 1e-12);
  return result();
}
