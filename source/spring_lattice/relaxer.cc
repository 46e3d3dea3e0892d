#include <topofem/spring_lattice/relaxer.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace topofem::spring_lattice
{
  namespace
  {
    double
    now()
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
    }
  } // namespace

  RelaxationMonitor::RelaxationMonitor(const StoppingRules &rules, RelaxationResult &result)
    : rules(rules)
    , result(result)
    , start(now())
    , previous_energy(std::numeric_limits<double>::quiet_NaN())
    , best_energy(std::numeric_limits<double>::infinity())
  {
    result = RelaxationResult();
  }

  bool
  RelaxationMonitor::record(const unsigned int         k,
                            const double               energy,
                            const std::vector<double> &gradient,
                            const double               step,
                            const unsigned int         evaluations,
                            const std::vector<double> &x)
  {
    const double max_force = max_nodal_norm(gradient);
    result.seconds         = now() - start;
    result.history.push_back({k, energy, max_force, step, evaluations, result.seconds});
    result.iterations  = k;
    result.evaluations = evaluations;
    result.energy      = energy;
    result.max_force   = max_force;
    if (k == 0)
      initial_energy = energy;

    bool done = false;
    if (!std::isfinite(energy) || !std::isfinite(max_force))
      result.reason = "the energy or the forces are not finite: the relaxation diverged", done = true,
      result.diverged = true;
    else if (k > 0 && energy > 1e6 * std::max(initial_energy, 1e-12))
      result.reason = "the energy grew a millionfold (" + std::to_string(initial_energy) + " -> " +
                      std::to_string(energy) + "): the relaxation diverges",
      done = true, result.diverged = true;
    else if (max_force <= rules.force_tolerance)
      result.converged = true, result.reason = "max force below tolerance", done = true;
    else if (k > 0 && rules.energy_tolerance > 0. &&
             std::abs(previous_energy - energy) <= rules.energy_tolerance * std::abs(energy))
      result.converged = true, result.reason = "relative energy change below tolerance", done = true;
    else if (k >= rules.max_iterations)
      result.reason = "iteration cap reached", done = true;
    else if (stagnated(energy))
      result.reason = "no energy decrease in " + std::to_string(stagnation_window) +
                      " iterations: at round-off level, the force tolerance is too small",
      done = true;
    previous_energy = energy;
    // Frames of valid states only: every frame interval, and the last state.
    if (!result.diverged && rules.on_frame && rules.frame_interval > 0 && (k % rules.frame_interval == 0 || done))
      rules.on_frame(k, x);
    return done;
  }

  bool
  RelaxationMonitor::stagnated(const double energy)
  {
    // Progress is a decrease of the best energy by more than round-off.
    if (std::isinf(best_energy) || energy < best_energy - 1e-14 * std::abs(best_energy))
      {
        best_energy             = std::min(best_energy, energy);
        iterations_without_gain = 0;
        return false;
      }
    return ++iterations_without_gain >= stagnation_window;
  }

  void
  RelaxationMonitor::stop(const std::string &reason)
  {
    result.converged = false;
    result.reason    = reason;
  }
  double
  move_and_evaluate(const Objective &f, std::vector<double> &x, const std::vector<double> &v, const double h,
                    double &energy, std::vector<double> &gradient, unsigned int &evaluations)
  {
    double step2 = 0.;
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += h * v[i], step2 += h * h * v[i] * v[i];
    energy = f.value_and_gradient(x, gradient);
    f.remove_rigid_motion(x, gradient);
    ++evaluations;
    return std::sqrt(step2);
  }
} // namespace topofem::spring_lattice
