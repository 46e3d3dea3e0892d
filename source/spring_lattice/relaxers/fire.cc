// FIRE (Bitzek et al., PRL 97, 170201, 2006): damped inertial dynamics that
// mixes the velocity towards the force direction and restarts when the power
// F.v turns negative. Not monotone in energy, but robust and cheap per step.
#include <topofem/spring_lattice/relaxer.h>

#include <cmath>

namespace topofem::spring_lattice
{
  namespace
  {
    class Fire : public Relaxer
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("FIRE");
        prm.declare_entry("Time step", "0.05", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Initial time step of the (unit-mass) dynamics.");
        prm.declare_entry("Maximum time step", "0.5", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Largest time step; for springs of stiffness k and unit mass stable "
                          "up to about 1/sqrt(k z) with z neighbours.");
        prm.declare_entry("Maximum displacement", "0.01", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Largest displacement of any node in one step (safeguard).");
        prm.leave_subsection();
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("FIRE");
        dt0    = prm.get_double("Time step");
        dt_max = prm.get_double("Maximum time step");
        max_dx = prm.get_double("Maximum displacement");
        prm.leave_subsection();
        if (!(dt0 > 0.) || !(dt_max >= dt0))
          throw InputError("Spring lattice/Relaxer/FIRE/Maximum time step",
                           "need 0 < Time step <= Maximum time step");
        if (!(max_dx > 0.))
          throw InputError("Spring lattice/Relaxer/FIRE/Maximum displacement", "must be positive");
      }

      RelaxationResult
      minimize(const Objective &f, std::vector<double> &x, const StoppingRules &rules) const override
      {
        RelaxationResult    result;
        RelaxationMonitor   monitor(rules, result);
        const std::size_t   n = x.size();
        std::vector<double> g, v(n, 0.);
        const double  alpha0 = 0.1, f_inc = 1.1, f_dec = 0.5, f_alpha = 0.99;
        const unsigned n_min = 5;
        double        dt = dt0, alpha = alpha0;
        unsigned int  since_restart = 0;
        monitor.keep("velocity", v), monitor.keep("time step", dt), monitor.keep("alpha", alpha);
        monitor.keep("steps since restart", since_restart);
        double       e     = 0.;
        unsigned int evals = 0;
        const unsigned int next = monitor.begin(f, x, e, g, evals);
        if (next == 0)
          return result;
        for (unsigned int k = next;; ++k)
          {
            // Semi-implicit Euler: v += dt F, then the FIRE mixing, then x += dt v.
            double power = 0., v2 = 0., f2 = 0.;
            for (std::size_t i = 0; i < n; ++i)
              {
                v[i] -= dt * g[i];
                power -= g[i] * v[i];
                v2 += v[i] * v[i];
                f2 += g[i] * g[i];
              }
            if (power > 0.)
              {
                const double scale = f2 > 0. ? alpha * std::sqrt(v2 / f2) : 0.;
                for (std::size_t i = 0; i < n; ++i)
                  v[i] = (1. - alpha) * v[i] - scale * g[i];
                if (++since_restart > n_min)
                  dt = std::min(dt * f_inc, dt_max), alpha *= f_alpha;
              }
            else
              {
                std::fill(v.begin(), v.end(), 0.);
                dt *= f_dec;
                alpha         = alpha0;
                since_restart = 0;
              }
            double vmax = 0.;
            for (std::size_t i = 0; i + 2 < n; i += 3)
              vmax = std::max(vmax, std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]));
            const double h    = vmax * dt > max_dx ? max_dx / vmax : dt;
            const double step = move_and_evaluate(f, x, v, h, e, g, evals);
            if (monitor.record(k, e, g, step, evals, x))
              return result;
          }
      }

    private:
      double dt0 = 0.05, dt_max = 0.5, max_dx = 0.01;
    };
  } // namespace
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_RELAXER(
  "fire",
  "Fast inertial relaxation engine (FIRE): damped dynamics with adaptive time step; not "
  "monotone in energy.",
  [] { return std::make_unique<topofem::spring_lattice::Fire>(); },
  &topofem::spring_lattice::Fire::declare_parameters)
