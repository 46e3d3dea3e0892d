// Springs with intrinsic viscosity (a dashpot eta per spring, Kelvin-Voigt)
// and node friction gamma against the surroundings:
//   gamma v_i + sum_s eta (u_s . (v_j - v_i)) (du_s/dx_i) = -dE/dx_i,
// i.e. (gamma 1 + eta B^T B) v = -grad E with B the spring-direction
// incidence matrix (row s: -u_s at node i, +u_s at node j). The velocity
// system is symmetric positive definite and solved matrix-free by conjugate
// gradients each step; positions advance by explicit Euler, x += dt v.
// A spring's mismatch l - l0 between two free nodes then decays by exactly
// (1 - 2 k dt / (gamma + 2 eta)) per step.
#include <topofem/spring_lattice/relaxer.h>

#include <cmath>

namespace topofem::spring_lattice
{
  namespace
  {
    class KelvinVoigt : public Relaxer
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Kelvin-Voigt");
        prm.declare_entry("Time step", "0.01", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Explicit Euler time step of the positions.");
        prm.declare_entry("Friction coefficient", "1", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Extrinsic viscosity gamma per node (> 0: it also fixes the rigid modes' velocity).");
        prm.declare_entry("Spring viscosity", "1", dealii::Patterns::Double(0.),
                          "Dashpot eta of every spring: force eta dl/dt along the spring.");
        prm.leave_subsection();
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Kelvin-Voigt");
        dt    = prm.get_double("Time step");
        gamma = prm.get_double("Friction coefficient");
        eta   = prm.get_double("Spring viscosity");
        prm.leave_subsection();
        if (!(dt > 0.) || !(gamma > 0.))
          throw InputError("Spring lattice/Relaxer/Kelvin-Voigt/Friction coefficient",
                           "Time step and Friction coefficient must be positive");
      }

      double
      time_per_iteration() const override
      {
        return dt;
      }

      // The springs are read from the objective's lattice; Kelvin-Voigt needs
      // the connectivity, so it works on SpringEnergy only.
      RelaxationResult
      minimize(const Objective &f, std::vector<double> &x, const StoppingRules &rules) const override
      {
        const auto *energy = dynamic_cast<const SpringEnergy *>(&f);
        if (!energy)
          throw std::logic_error("the Kelvin-Voigt relaxer needs a spring energy");
        const auto &[node_i, node_j] = energy->connectivity();
        const std::size_t n = x.size(), m = node_i.size();
        RelaxationResult    result;
        RelaxationMonitor   monitor(rules, result);
        std::vector<double> g, v(n, 0.), r(n), p(n), q(n), u(3 * m);
        monitor.keep("velocity", v); // the warm start of the next solve
        double             e     = 0.;
        unsigned int       evals = 0;
        const unsigned int next  = monitor.begin(f, x, e, g, evals);
        if (next == 0)
          return result;
        // y = (gamma 1 + eta B^T B) z with the spring directions u.
        const auto apply = [&](const std::vector<double> &z, std::vector<double> &y) {
          for (std::size_t i = 0; i < n; ++i)
            y[i] = gamma * z[i];
          for (std::size_t s = 0; s < m; ++s)
            {
              const double *us = &u[3 * s], *zi = &z[3 * node_i[s]], *zj = &z[3 * node_j[s]];
              const double  rate = eta * (us[0] * (zj[0] - zi[0]) + us[1] * (zj[1] - zi[1]) + us[2] * (zj[2] - zi[2]));
              double       *yi = &y[3 * node_i[s]], *yj = &y[3 * node_j[s]];
              for (unsigned int d = 0; d < 3; ++d)
                yj[d] += rate * us[d], yi[d] -= rate * us[d];
            }
        };
        const auto dot = [](const std::vector<double> &a, const std::vector<double> &b) {
          double s = 0.;
          for (std::size_t i = 0; i < a.size(); ++i)
            s += a[i] * b[i];
          return s;
        };
        for (unsigned int k = next;; ++k)
          {
            for (std::size_t s = 0; s < m; ++s)
              {
                double d[3], l2 = 0.;
                for (unsigned int c = 0; c < 3; ++c)
                  d[c] = x[3 * node_j[s] + c] - x[3 * node_i[s] + c], l2 += d[c] * d[c];
                const double inv = l2 > 0. ? 1. / std::sqrt(l2) : 0.;
                for (unsigned int c = 0; c < 3; ++c)
                  u[3 * s + c] = d[c] * inv;
              }
            // CG for (gamma + eta B^T B) v = -g, warm-started from the last v.
            apply(v, q);
            for (std::size_t i = 0; i < n; ++i)
              r[i] = -g[i] - q[i];
            p            = r;
            double rr    = dot(r, r);
            const double stop = 1e-24 * std::max(dot(g, g), 1e-300);
            for (unsigned int it = 0; it < 1000 && rr > stop; ++it)
              {
                apply(p, q);
                const double a = rr / dot(p, q);
                for (std::size_t i = 0; i < n; ++i)
                  v[i] += a * p[i], r[i] -= a * q[i];
                const double rr_new = dot(r, r);
                for (std::size_t i = 0; i < n; ++i)
                  p[i] = r[i] + (rr_new / rr) * p[i];
                rr = rr_new;
              }
            const double step = move_and_evaluate(f, x, v, dt, e, g, evals);
            if (monitor.record(k, e, g, step, evals, x))
              return result;
          }
      }

    private:
      double dt = 0.01, gamma = 1., eta = 1.;
    };
  } // namespace
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_RELAXER(
  "kelvin-voigt",
  "Dynamics with a dashpot per spring (intrinsic viscosity, Kelvin-Voigt) and node friction: "
  "time-dependent relaxation, velocities from a CG solve per step.",
  [] { return std::make_unique<topofem::spring_lattice::KelvinVoigt>(); },
  &topofem::spring_lattice::KelvinVoigt::declare_parameters)
