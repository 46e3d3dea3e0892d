// Spring-lattice performance (issue 5):
//  1. TopoSPAM's dome on its own lattice and rest lengths, relaxed from its
//     initial positions until the state is at least as good as TopoSPAM's end
//     state: max |f| <= its residual 1.573e-5 AND energy <= its final energy
//     (the force test alone is also met by the nearly flat, unbuckled state,
//     a saddle point the fast relaxers pass early). TopoSPAM took 527,994
//     iterations and 214.8 s (1 core). Target: at least 50x less wall time (< 4.3 s).
//  2. Cost per energy+gradient evaluation and per L-BFGS iteration against the
//     number of springs, 1e3 ... 1e6 (target: linear).
// Prints a Markdown report (also written to lattice_benchmark.md).
#include <topofem/spring_lattice/energy.h>
#include <topofem/spring_lattice/lattice_source.h>
#include <topofem/spring_lattice/relaxer.h>

#include "dome_common.h"
#include "test_tools.h"

#include <chrono>
#include <fstream>
#include <sstream>

using namespace lattice_test;

namespace
{
  double
  now()
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  std::unique_ptr<Relaxer>
  make_relaxer(const std::string &name, const std::vector<std::pair<std::string, std::string>> &set = {})
  {
    dealii::ParameterHandler prm;
    RelaxerRegistry::declare_all_parameters(prm);
    for (const auto &[path, value] : set)
      {
        const auto slash = path.find('/');
        prm.enter_subsection(path.substr(0, slash));
        prm.set(path.substr(slash + 1), value);
        prm.leave_subsection();
      }
    auto r = RelaxerRegistry::create(name);
    r->parse_parameters(prm);
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  const bool         quick = argc > 1 && std::string(argv[1]) == "--quick";
  std::ostringstream md;
  md.precision(4);

  // --- 1. The dome ---
  const Lattice dome = read_topospam_lattice(dome_directory());
  std::vector<Vec3> forces;
  const auto        theirs = read_topospam_final(dome_directory(), &forces);
  double            residual = 0.;
  for (const Vec3 &f : forces)
    residual = std::max(residual, f.norm());
  const double topospam_seconds = 214.8, topospam_iterations = 527994;
  const double height = dome_height(dome, theirs);

  SpringEnergy        dome_energy(dome, false);
  std::vector<double> g0;
  const double        their_energy = dome_energy.value_and_gradient(flatten(theirs), g0);
  md << "### TopoSPAM dome to TopoSPAM's residual (max |f| <= " << residual
     << " and E <= its final E = " << their_energy << ")\n\n"
     << "613 nodes per layer, 7609 springs, TopoSPAM's rest lengths and initial positions.\n\n"
     << "| relaxer | energy evaluations | wall time [s] | speed-up vs TopoSPAM (214.8 s) | "
        "distance to TopoSPAM's result / height |\n|---|---|---|---|---|\n";
  struct Case
  {
    std::string label, name;
    std::vector<std::pair<std::string, std::string>> set;
  };
  std::vector<Case> cases = {{"L-BFGS (m = 10)", "lbfgs", {}},
                             {"L-BFGS (m = 30)", "lbfgs", {{"L-BFGS/Memory", "30"}}},
                             {"FIRE", "fire", {{"FIRE/Maximum time step", "0.3"}}},
                             {"gradient descent (backtracking)", "gradient descent", {}}};
  if (!quick)
    cases.push_back({"overdamped dt = 0.01 (TopoSPAM's scheme)", "overdamped", {{"Overdamped/Time step", "0.01"}}});
  double lbfgs_seconds = 0.;
  for (const auto &c : cases)
    {
      SpringEnergy        energy(dome, c.name != "overdamped");
      StoppingRules       rules;
      rules.force_tolerance = 0.;
      rules.max_iterations  = 2000000;
      // Stop at the first iteration as good as TopoSPAM's end state.
      bool done = false;
      std::vector<double> x_done;
      // A relaxer-independent wrapper objective: checks E and max |f| at
      // every evaluation and throws once both criteria hold.
      struct Reached
      {};
      class Watch : public Objective
      {
      public:
        Watch(const Objective &f, double e_max, double f_max, std::vector<double> &x_done)
          : f(f), e_max(e_max), f_max(f_max), x_done(x_done)
        {}
        std::size_t
        size() const override
        {
          return f.size();
        }
        double
        value_and_gradient(const std::vector<double> &x, std::vector<double> &g) const override
        {
          const double e = f.value_and_gradient(x, g);
          ++evaluations;
          if (e <= e_max && max_nodal_norm(g) <= f_max)
            {
              x_done = x;
              throw Reached();
            }
          return e;
        }
        void
        remove_rigid_motion(const std::vector<double> &x, std::vector<double> &d) const override
        {
          f.remove_rigid_motion(x, d);
        }
        mutable unsigned int evaluations = 0;

      private:
        const Objective     &f;
        double               e_max, f_max;
        std::vector<double> &x_done;
      };
      Watch               watch(energy, their_energy, residual, x_done);
      std::vector<double> x       = flatten(dome.reference);
      const auto          relaxer = make_relaxer(c.name, c.set);
      const double        t0      = now();
      RelaxationResult    r;
      try
        {
          r = relaxer->minimize(watch, x, rules);
        }
      catch (const Reached &)
        {
          done = true;
          x    = x_done;
        }
      const double wall = now() - t0;
      r.evaluations     = watch.evaluations;
      if (c.name == "lbfgs" && lbfgs_seconds == 0.)
        lbfgs_seconds = wall;
      md << "| " << c.label << " | " << (done ? "" : "not reached: ") << r.evaluations << " | " << wall << " | "
         << topospam_seconds / wall << "x | " << distance_after_alignment(unflatten(x), theirs) / height
         << " |\n";
      std::cout << c.label << ": " << watch.evaluations << " evaluations, " << wall << " s"
                << (done ? "" : " (not reached)") << std::endl;
    }
  md << "\n(TopoSPAM: " << topospam_iterations << " iterations, " << topospam_seconds
     << " s. The distance column is nonzero because TopoSPAM's own end state is 4.7% of the height "
        "from force balance at that residual; see tests/spring_lattice/topospam_dome.cc.)\n\n";
  check_below("L-BFGS wall time to TopoSPAM's residual [s] (target: 214.8 s / 50)", lbfgs_seconds,
              topospam_seconds / 50.);

  // --- 2. Cost against the number of springs ---
  md << "### Cost against the number of springs (two-layer disks)\n\n"
     << "| springs | nodes | energy+gradient [ms] | per spring [ns] | L-BFGS iteration [ms] | per spring [ns] |\n"
     << "|---|---|---|---|---|---|\n";
  std::vector<double> per_spring;
  for (double spacing : {0.2, 0.1, 0.05, 0.025, 0.0125, 0.00625})
    {
      if (quick && spacing < 0.02)
        break;
      dealii::ParameterHandler prm;
      LatticeSourceRegistry::declare_all_parameters(prm);
      auto source = LatticeSourceRegistry::create("disk");
      source->parse_parameters(prm);
      LatticeOptions o;
      o.spacing   = spacing;
      o.thickness = 0.5 * spacing;
      Lattice lattice = source->create(o);
      // Rest lengths of a cone-making radial stretch, so that the L-BFGS
      // iterations do real work.
      for (Spring &s : lattice.springs)
        {
          const Vec3   m = 0.5 * (lattice.reference[s.i] + lattice.reference[s.j]);
          s.rest_length *= 1. + 0.3 * (m[0] * m[0] + m[1] * m[1]);
        }
      SpringEnergy        energy(lattice, true);
      std::vector<double> x = flatten(lattice.reference), g;
      for (std::size_t i = 2; i < x.size(); i += 3)
        x[i] += 0.01 * std::sin(7. * x[i - 2]) * std::cos(5. * x[i - 1]);
      const unsigned evals = std::max(3., 3e7 / lattice.springs.size());
      double         t0    = now();
      for (unsigned k = 0; k < evals; ++k)
        energy.value_and_gradient(x, g);
      const double eval = (now() - t0) / evals;
      StoppingRules rules;
      rules.force_tolerance = 0.;
      rules.max_iterations  = std::max(5., 3e6 / lattice.springs.size());
      const auto relaxer    = make_relaxer("lbfgs");
      t0                    = now();
      const auto   r        = relaxer->minimize(energy, x, rules);
      const double iter     = (now() - t0) / r.iterations;
      const double n        = lattice.springs.size();
      md << "| " << lattice.springs.size() << " | " << lattice.n_nodes() << " | " << 1e3 * eval << " | "
         << 1e9 * eval / n << " | " << 1e3 * iter << " | " << 1e9 * iter / n << " |\n";
      std::cout << n << " springs: " << 1e9 * eval / n << " ns/spring per evaluation, " << 1e9 * iter / n
                << " ns/spring per L-BFGS iteration" << std::endl;
      if (n >= 1e4)
        per_spring.push_back(iter / n);
    }
  md << "\n";
  // Linear cost: the time per spring and iteration varies by less than 3x
  // from 1e4 to 1e6 springs (memory hierarchy effects only).
  const auto [lo, hi] = std::minmax_element(per_spring.begin(), per_spring.end());
  check_below("max/min L-BFGS time per spring-iteration over 1e4..1e6 springs", *hi / *lo, 3.);

  std::cout << "\n" << md.str();
  std::ofstream("lattice_benchmark.md") << md.str();
  return result();
}
