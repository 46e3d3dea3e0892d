// The TopoSPAM dome (reference/README.md, spring_lattice_dome) on its own
// lattice with its rest lengths, relaxed to force balance by L-BFGS.
//
// TopoSPAM stops its overdamped relaxation when the mean displacement per step
// falls below 5e-8 (residual max |f| = 1.6e-5). The lattice's softest (bending)
// modes are then still relaxing: the converged dome lies 4-5% of the dome
// height away from TopoSPAM's final positions, at lower energy. This test
// asserts what holds independently of that: our energy and forces agree with
// TopoSPAM's at its positions, the minimum is unique (reached from TopoSPAM's
// start and from its end) and lower in energy than TopoSPAM's end state, and
// L-BFGS converges in a few thousand iterations (TopoSPAM: 527,994).
// The 1% reproduction of TopoSPAM's own run is lattice_topospam_replay.
#include <topofem/spring_lattice/energy.h>
#include <topofem/spring_lattice/relaxer.h>

#include "dome_common.h"
#include "test_tools.h"

using namespace lattice_test;

int
main()
{
  const Lattice lattice = read_topospam_lattice(dome_directory());
  check("613 nodes per layer, 7609 springs",
        lattice.n_surface == 613 && lattice.n_nodes() == 1226 && lattice.springs.size() == 7609);
  std::vector<Vec3>       forces;
  const std::vector<Vec3> theirs = read_topospam_final(dome_directory(), &forces);

  // Our force -dE/dx at TopoSPAM's final positions equals its reported residual.
  // The file rounds positions to 6 digits (|dx| <= 5e-7 per coordinate for
  // |x| < 1): each spring length is off by <= 1.8e-6, a node with <= 20 springs
  // by 3.5e-5 in force.
  SpringEnergy        energy(lattice, true);
  std::vector<double> g;
  const double        their_energy = energy.value_and_gradient(flatten(theirs), g);
  double              their_residual = 0., mismatch = 0.;
  for (unsigned int i = 0; i < theirs.size(); ++i)
    {
      their_residual = std::max(their_residual, forces[i].norm());
      const Vec3 ours{{-g[3 * i], -g[3 * i + 1], -g[3 * i + 2]}};
      mismatch = std::max(mismatch, (ours - forces[i]).norm());
    }
  std::cout << "TopoSPAM: residual max |f| = " << their_residual << ", energy " << their_energy
            << std::endl;
  check_below("|our force - TopoSPAM's force| at its positions", mismatch, 3.5e-5);

  dealii::ParameterHandler prm;
  RelaxerRegistry::declare_all_parameters(prm);
  auto relaxer = RelaxerRegistry::create("lbfgs");
  relaxer->parse_parameters(prm);
  StoppingRules rules;
  rules.force_tolerance = 1e-9;
  rules.max_iterations  = 20000;

  std::vector<double> from_start = flatten(lattice.reference);
  const auto          r = relaxer->minimize(energy, from_start, rules);
  std::cout << "L-BFGS from TopoSPAM's start: " << r.iterations << " iterations, " << r.seconds
            << " s, max force " << r.max_force << ", energy " << r.energy << std::endl;
  check("L-BFGS converged to max force 1e-9", r.converged);
  check_below("L-BFGS iterations (TopoSPAM: 527994; at most 1% of that)", r.iterations, 5280);
  check("converged energy below TopoSPAM's final energy", r.energy < their_energy);

  std::vector<double> from_end = flatten(theirs);
  const auto          r2 = relaxer->minimize(energy, from_end, rules);
  check("L-BFGS from TopoSPAM's end converged", r2.converged);
  const double height = dome_height(lattice, unflatten(from_start));
  std::cout << "dome height (apex to rim centre) " << height << std::endl;
  check_below("same minimum from TopoSPAM's start and end (distance / height)",
              distance_after_alignment(unflatten(from_start), unflatten(from_end)) / height,
              1e-4);
  // How far TopoSPAM stopped from force balance (information, see above):
  std::cout << "TopoSPAM's end to the converged dome: "
            << distance_after_alignment(theirs, unflatten(from_start)) / height
            << " of the height" << std::endl;
  // The reference notes a rim-to-apex height of about 0.85 for TopoSPAM's state.
  check_close("dome height vs README's ~0.85", height, 0.85, 0.1);
  return result();
}
