// Limited-memory BFGS (Nocedal & Wright, Alg. 7.4/7.5) with a backtracking
// Armijo line search; falls back to steepest descent when the quasi-Newton
// direction is not a descent direction. Every accepted step lowers the energy.
#include <topofem/spring_lattice/relaxer.h>

#include <cmath>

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
        // Ring buffer of the last `memory` pairs; slot (first + m) % memory is
        // the m-th oldest. Buffers are reused, so no allocation per iteration.
        std::vector<std::vector<double>> S(memory), Y(memory);
        std::vector<double>              rho(memory), alpha_k(memory);
        unsigned int                     first = 0, count = 0;
        monitor.keep("s", S), monitor.keep("y", Y), monitor.keep("rho", rho);
        monitor.keep("first", first), monitor.keep("count", count);
        const auto   slot  = [&](unsigned int m) { return (first + m) % memory; };
        double       e     = 0.;
        unsigned int evals = 0;
        const unsigned int next = monitor.begin(f, x, e, g, evals);
        if (next == 0)
          return result;
        for (unsigned int k = next;; ++k)
          {
            // Two-loop recursion: d = -H g.
            d = g;
            for (int m = int(count) - 1; m >= 0; --m)
              {
                const unsigned int q = slot(m);
                alpha_k[q]           = rho[q] * dot(S[q], d);
                const double a       = alpha_k[q];
                const double *y      = Y[q].data();
                for (std::size_t i = 0; i < n; ++i)
                  d[i] -= a * y[i];
              }
            const unsigned int newest = count > 0 ? slot(count - 1) : 0;
            const double gamma = count == 0 ? 1. : dot(S[newest], Y[newest]) / dot(Y[newest], Y[newest]);
            for (double &v : d)
              v *= gamma;
            for (unsigned int m = 0; m < count; ++m)
              {
                const unsigned int q    = slot(m);
                const double       beta = rho[q] * dot(Y[q], d);
                const double       c    = alpha_k[q] - beta;
                const double      *sq   = S[q].data();
                for (std::size_t i = 0; i < n; ++i)
                  d[i] += c * sq[i];
              }
            for (double &v : d)
              v = -v;
            double slope = dot(g, d);
            if (!(slope < 0.))
              {
                count = 0;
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
            // The new pair goes into the oldest slot when the buffer is full.
            const unsigned int q = count < memory ? slot(count) : first;
            S[q].resize(n), Y[q].resize(n);
            double sy = 0., yy = 0., ss = 0.;
            for (std::size_t i = 0; i < n; ++i)
              {
                const double si = trial[i] - x[i], yi = g_trial[i] - g[i];
                S[q][i] = si, Y[q][i] = yi;
                sy += si * yi, yy += yi * yi, ss += si * si;
              }
            const double step = std::sqrt(ss);
            if (sy > 1e-16 * yy)
              {
                rho[q] = 1. / sy;
                if (count < memory)
                  ++count;
                else
                  first = (first + 1) % memory;
              }
            else if (count == memory)
              {
                // The oldest pair was overwritten by a rejected one: drop it.
                first = (first + 1) % memory;
                --count;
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
