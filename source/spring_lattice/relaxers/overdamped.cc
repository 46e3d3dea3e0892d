// Overdamped dynamics with extrinsic viscosity: friction of the nodes against
// the surroundings, gamma dx/dt = -dE/dx, integrated by explicit Euler steps.
// With gamma = 1, dt = 0.01 and the mean-displacement stop this is TopoSPAM's
// relaxer; unlike the minimisers it follows the physical time-dependent
// relaxation (frames are at time k dt).
#include <topofem/spring_lattice/relaxer.h>

#include <cmath>

namespace topofem::spring_lattice
{
  namespace
  {
    class Overdamped : public Relaxer
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Overdamped");
        prm.declare_entry("Time step", "0.01", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Explicit Euler time step dt; stable for dt < 2 gamma / (largest "
                          "eigenvalue of the stiffness matrix), about gamma / (k z) for z neighbours.");
        prm.declare_entry("Friction coefficient", "1", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Extrinsic viscosity gamma: drag force per node and unit velocity.");
        prm.declare_entry("Mean displacement tolerance", "0", dealii::Patterns::Double(0.),
                          "Also stop when the mean nodal displacement of one step falls below this "
                          "(TopoSPAM's criterion; 0: off).");
        prm.leave_subsection();
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Overdamped");
        dt             = prm.get_double("Time step");
        gamma          = prm.get_double("Friction coefficient");
        mean_step_stop = prm.get_double("Mean displacement tolerance");
        prm.leave_subsection();
        if (!(dt > 0.))
          throw InputError("Spring lattice/Relaxer/Overdamped/Time step", "must be positive");
        if (!(gamma > 0.))
          throw InputError("Spring lattice/Relaxer/Overdamped/Friction coefficient",
                           "must be positive");
      }

      double
      time_per_iteration() const override
      {
        return dt;
      }

      RelaxationResult
      minimize(const Objective &f, std::vector<double> &x, const StoppingRules &rules) const override
      {
        RelaxationResult    result;
        RelaxationMonitor   monitor(rules, result);
        std::vector<double> g;
        double              e     = 0.;
        unsigned int        evals = 0;
        const unsigned int  next  = monitor.begin(f, x, e, g, evals);
        if (next == 0)
          return result;
        const double h = dt / gamma;
        for (unsigned int k = next;; ++k)
          {
            double mean_step = 0., step2 = 0.;
            for (std::size_t i = 0; i + 2 < x.size(); i += 3)
              {
                const double a = h * g[i], b = h * g[i + 1], c = h * g[i + 2];
                x[i] -= a, x[i + 1] -= b, x[i + 2] -= c;
                const double s2 = a * a + b * b + c * c;
                step2 += s2;
                mean_step += std::sqrt(s2);
              }
            mean_step /= double(x.size() / 3);
            e = f.value_and_gradient(x, g);
            f.remove_rigid_motion(x, g);
            ++evals;
            if (monitor.record(k, e, g, std::sqrt(step2), evals, x,
                               mean_step <= mean_step_stop ? "mean displacement per step below tolerance" : nullptr))
              return result;
          }
      }

    private:
      double dt = 0.01, gamma = 1., mean_step_stop = 0.;
    };
  } // namespace
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_RELAXER(
  "overdamped",
  "Explicit overdamped dynamics gamma dx/dt = -grad E (extrinsic viscosity; TopoSPAM's "
  "relaxer): physical time-dependent relaxation, slow to converge.",
  [] { return std::make_unique<topofem::spring_lattice::Overdamped>(); },
  &topofem::spring_lattice::Overdamped::declare_parameters)
