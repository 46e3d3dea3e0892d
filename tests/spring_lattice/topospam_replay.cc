// TopoSPAM's dome run replayed: its lattice, rest lengths and initial
// positions, its relaxer (explicit overdamped steps, dt = 0.01, friction 1)
// and its stopping rule (mean displacement per step < 5e-8) must give its final
// node positions within 1% of the dome height after removing rigid motion
// (verification.md §D, issue 5), in about its 527,994 iterations.
#include <topofem/spring_lattice/energy.h>
#include <topofem/spring_lattice/relaxer.h>

#include "dome_common.h"
#include "test_tools.h"

using namespace lattice_test;

int
main()
{
  const Lattice           lattice = read_topospam_lattice(dome_directory());
  const std::vector<Vec3> theirs  = read_topospam_final(dome_directory());
  SpringEnergy            energy(lattice, false); // TopoSPAM does not pin rigid modes

  dealii::ParameterHandler prm;
  RelaxerRegistry::declare_all_parameters(prm);
  prm.enter_subsection("Overdamped");
  prm.set("Time step", "0.01");
  prm.set("Mean displacement tolerance", "5e-8");
  prm.leave_subsection();
  auto relaxer = RelaxerRegistry::create("overdamped");
  relaxer->parse_parameters(prm);
  StoppingRules rules;
  rules.force_tolerance = 0.;
  rules.max_iterations  = 1000000;
  std::vector<double> x = flatten(lattice.reference);
  const auto          r = relaxer->minimize(energy, x, rules);
  std::cout << "overdamped: " << r.iterations << " iterations, " << r.seconds << " s, max force "
            << r.max_force << " (" << r.reason << ")" << std::endl;
  check("stopped by the mean-displacement rule", r.converged);
  check_close("iterations vs TopoSPAM's 527994 (1%)", r.iterations, 527994, 5280);
  const double height = dome_height(lattice, theirs);
  check_below("max node distance to TopoSPAM's result / dome height",
              distance_after_alignment(unflatten(x), theirs) / height, 0.01);
  return result();
}
