// Limited-memory BFGS (Nocedal & Wright, Alg. 7.4/7.5) with a backtracking
// Armijo line search; falls back to steepest descent when the quasi-Newton
// direction is not a descent direction. Every accepted step lowers the energy.
#include <topofem/spring_lattice/relaxer.h>

#include <cmath>
#include <deque>

namespace topofem::spring_lattice
{
  namespace
  {
    double
    dot(const std::vector<double> &a, const std::vector<double> &b)
    {
      double s = 0.;
      for (std::size_t i = 0; i < a.size(); ++i)
        s += a[i] * b[i];
      return s;
    }

    class LBFGS : public Relaxer
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("L-BFGS");
        prm.declare_entry("Memory", "10", dealii::Patterns::Integer(1, 1000),
                          "Number of stored correction pairs (s, y).");
        prm.declare_entry("Armijo constant", "1e-4", dealii::Patterns::Double(0., 0.5),
                          "Sufficient decrease constant of the backtracking line search.");
        prm.declare_entry("Maximum step", "0.1", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "Largest displacement of any node in one step (safeguard for the "
                          "first steps, when the curvature estimate is poor).");
        prm.leave_subsection();
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("L-BFGS");
        memory   = prm.get_integer("Memory");
        armijo   = prm.get_double("Armijo constant");
        max_step = prm.get_double("Maximum step");
        prm.leave_subsection();
        if (!(max_step > 0.))
          throw InputError("Spring lattice/Relaxer/L-BFGS/Maximum step", "must be positive");
      }

      RelaxationResult
      minimize(const Objective &f, std::vector<double> &x, const StoppingRules &rules) const override
      {
        RelaxationResult    result;
        RelaxationMonitor   monitor(rules, result);
        const std::size_t   n = x.size();
        std::vector<double> g, d(n), trial(n), g_trial;
        double              e = f.value_and_gradient(x, g);
        f.remove_rigid_motion(x, g);
        unsigned int evals = 1;
        if (monitor.record(0, e, g, 0., evals, x))
          return result;
        std::deque<std::vector<double>> S, Y;
        std::deque<double>              rho;
        std::vector<double>             alpha_k(memory);
        for (unsigned int k = 1;; ++k)
          {
            // Two-loop recursion: d = -H g.
            d = g;
            for (int m = int(S.size()) - 1; m >= 0; --m)
              {
                alpha_k[m] = rho[m] * dot(S[m], d);
                for (std::size_t i = 0; i < n; ++i)
                  d[i] -= alpha_k[m] * Y[m][i];
              }
            const double gamma = S.empty() ? 1. : dot(S.back(), Y.back()) / dot(Y.back(), Y.back());
            for (double &v : d)
              v *= gamma;
            for (std::size_t m = 0; m < S.size(); ++m)
              {
                const double beta = rho[m] * dot(Y[m], d);
                for (std::size_t i = 0; i < n; ++i)
                  d[i] += (alpha_k[m] - beta) * S[m][i];
              }
            for (double &v : d)
              v = -v;
            double slope = dot(g, d);
            if (!(slope < 0.))
              {
                S.clear(), Y.clear(), rho.clear();
                d = g;
                for (double &v : d)
                  v = -v;
                slope = dot(g, d);
              }
            // Cap the largest nodal displacement of the full step.
            double t = 1.;
            const double dmax = max_nodal_norm(d);
            if (dmax * t > max_step)
              t = max_step / dmax;
            double e_trial = 0.;
            bool   accepted = false;
            for (unsigned int tries = 0; tries < 60; ++tries)
              {
                for (std::size_t i = 0; i < n; ++i)
                  trial[i] = x[i] + t * d[i];
                e_trial = f.value_and_gradient(trial, g_trial);
                ++evals;
                if (e_trial <= e + armijo * t * slope)
                  {
                    accepted = true;
                    break;
                  }
                t *= 0.5;
              }
            if (!accepted)
              {
                // At round-off level the energy cannot decrease any more.
                monitor.stop("line search failed (energy at round-off level?)");
                return result;
              }
            f.remove_rigid_motion(trial, g_trial);
            std::vector<double> s(n), y(n);
            for (std::size_t i = 0; i < n; ++i)
              s[i] = trial[i] - x[i], y[i] = g_trial[i] - g[i];
            const double sy = dot(s, y);
            const double step = std::sqrt(dot(s, s));
            if (sy > 1e-16 * dot(y, y))
              {
                if (S.size() == memory)
                  S.pop_front(), Y.pop_front(), rho.pop_front();
                S.push_back(std::move(s));
                Y.push_back(std::move(y));
                rho.push_back(1. / sy);
              }
            x.swap(trial);
            g.swap(g_trial);
            e = e_trial;
            if (monitor.record(k, e, g, step, evals, x))
              return result;
          }
      }

    private:
      unsigned int memory   = 10;
      double       armijo   = 1e-4;
      double       max_step = 0.1;
    };
  } // namespace
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_RELAXER(
  "lbfgs",
  "Limited-memory BFGS with backtracking line search: monotone energy decrease, typically "
  "orders of magnitude fewer iterations than gradient descent.",
  [] { return std::make_unique<topofem::spring_lattice::LBFGS>(); },
  &topofem::spring_lattice::LBFGS::declare_parameters)
