// Steepest descent with a backtracking (Armijo) line search: every accepted
// step lowers the energy, so the energy decreases monotonically.
#include <topofem/spring_lattice/relaxer.h>

namespace topofem::spring_lattice
{
  namespace
  {
    class GradientDescent : public Relaxer
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Gradient descent");
        prm.declare_entry("Initial step", "0.1", dealii::Patterns::Double(0., dealii::Patterns::Double::max_double_value),
                          "First trial step length alpha (x <- x - alpha grad E). After an accepted "
                          "step the trial grows by 'Growth factor'; a rejected one is halved.");
        prm.declare_entry("Growth factor", "1.2", dealii::Patterns::Double(1., 10.),
                          "Factor applied to the step length after each accepted step.");
        prm.declare_entry("Armijo constant", "1e-4", dealii::Patterns::Double(0., 0.5),
                          "Sufficient decrease: accept E(x - a g) <= E(x) - c a |g|^2.");
        prm.leave_subsection();
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Gradient descent");
        initial_step = prm.get_double("Initial step");
        growth       = prm.get_double("Growth factor");
        armijo       = prm.get_double("Armijo constant");
        prm.leave_subsection();
        if (!(initial_step > 0.))
          throw InputError("Spring lattice/Relaxer/Gradient descent/Initial step",
                           "the step length must be positive");
      }

      RelaxationResult
      minimize(const Objective &f, std::vector<double> &x, const StoppingRules &rules) const override
      {
        RelaxationResult  result;
        RelaxationMonitor monitor(rules, result);
        std::vector<double> g, trial(x.size()), g_trial;
        double              alpha = initial_step;
        monitor.keep("step", alpha);
        double       e     = 0.;
        unsigned int evals = 0;
        const unsigned int next = monitor.begin(f, x, e, g, evals);
        if (next == 0)
          return result;
        for (unsigned int k = next;; ++k)
          {
            double g2 = 0.;
            for (double v : g)
              g2 += v * v;
            double e_trial = 0.;
            bool   accepted = false;
            for (unsigned int tries = 0; tries < 60; ++tries)
              {
                for (std::size_t i = 0; i < x.size(); ++i)
                  trial[i] = x[i] - alpha * g[i];
                e_trial = f.value_and_gradient(trial, g_trial);
                ++evals;
                if (e_trial <= e - armijo * alpha * g2)
                  {
                    accepted = true;
                    break;
                  }
                alpha *= 0.5;
              }
            if (!accepted)
              {
                monitor.stop("line search failed (no decrease at the smallest step)");
                return result;
              }
            x.swap(trial);
            g.swap(g_trial);
            f.remove_rigid_motion(x, g);
            const double step = alpha * std::sqrt(g2);
            e                 = e_trial;
            alpha *= growth;
            if (monitor.record(k, e, g, step, evals, x))
              return result;
          }
      }

    private:
      double initial_step = 0.1, growth = 1.2, armijo = 1e-4;
    };
  } // namespace
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_RELAXER(
  "gradient descent",
  "Steepest descent with backtracking line search (Armijo): guaranteed monotone energy "
  "decrease; slow for stiff or large lattices.",
  [] { return std::make_unique<topofem::spring_lattice::GradientDescent>(); },
  &topofem::spring_lattice::GradientDescent::declare_parameters)
