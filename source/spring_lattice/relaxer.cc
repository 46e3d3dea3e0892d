#include <topofem/core/named_vectors.h>
#include <topofem/spring_lattice/relaxer.h>

#include <chrono>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>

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

  void
  RelaxationMonitor::keep(const std::string &name, double &value)
  {
    save_memory[name]    = [&value](std::vector<double> &v) { v = {value}; };
    restore_memory[name] = [&value](const std::vector<double> &v) { value = v.at(0); };
  }

  void
  RelaxationMonitor::keep(const std::string &name, unsigned int &value)
  {
    save_memory[name]    = [&value](std::vector<double> &v) { v = {double(value)}; };
    restore_memory[name] = [&value](const std::vector<double> &v) { value = static_cast<unsigned int>(v.at(0)); };
  }

  void
  RelaxationMonitor::keep(const std::string &name, std::vector<double> &values)
  {
    save_memory[name]    = [&values](std::vector<double> &v) { v = values; };
    restore_memory[name] = [&values](const std::vector<double> &v) { values = v; };
  }

  void
  RelaxationMonitor::keep(const std::string &name, std::vector<std::vector<double>> &values)
  {
    // Flattened, preceded by the number of vectors and their sizes.
    save_memory[name] = [&values](std::vector<double> &v) {
      v = {double(values.size())};
      for (const auto &u : values)
        v.push_back(double(u.size()));
      for (const auto &u : values)
        v.insert(v.end(), u.begin(), u.end());
    };
    restore_memory[name] = [&values](const std::vector<double> &v) {
      const std::size_t n = static_cast<std::size_t>(v.at(0));
      values.assign(n, {});
      std::size_t offset = 1 + n;
      for (std::size_t i = 0; i < n; ++i)
        {
          const std::size_t size = static_cast<std::size_t>(v.at(1 + i));
          if (offset + size > v.size())
            throw std::runtime_error("a relaxer memory entry is shorter than its sizes say");
          values[i].assign(v.begin() + offset, v.begin() + offset + size);
          offset += size;
        }
    };
  }

  unsigned int
  RelaxationMonitor::begin(const Objective &f, std::vector<double> &x, double &energy, std::vector<double> &gradient,
                           unsigned int &evaluations)
  {
    if (!rules.resume)
      {
        energy = f.value_and_gradient(x, gradient);
        f.remove_rigid_motion(x, gradient);
        evaluations = 1;
        return record(0, energy, gradient, 0., evaluations, x) ? 0 : 1;
      }
    const RelaxationState &state = *rules.resume;
    if (state.x.size() != x.size() || state.gradient.size() != x.size() || state.monitor.size() != 5)
      throw std::runtime_error("the relaxation state does not fit this lattice (" + std::to_string(state.x.size()) +
                               " coordinates, " + std::to_string(x.size()) + " expected)");
    x           = state.x;
    gradient    = state.gradient;
    energy      = state.energy;
    result      = state.result;
    evaluations = result.evaluations;
    previous_energy         = state.monitor[0];
    best_energy             = state.monitor[1];
    initial_energy          = state.monitor[2];
    iterations_without_gain = static_cast<unsigned int>(state.monitor[3]);
    start                   = now() - result.seconds;
    for (const auto &[name, restore] : restore_memory)
      {
        const auto it = state.memory.find(name);
        if (it == state.memory.end())
          throw std::runtime_error("the relaxation state has no '" + name + "' (written by another relaxer?)");
        restore(it->second);
      }
    bool done = state.monitor[4] != 0.;
    // A relaxation stopped by the iteration cap continues if the cap was raised.
    if (done && !result.converged && !result.diverged && result.reason == iteration_cap_reason &&
        result.iterations < rules.max_iterations)
      done = false, result.reason.clear();
    return done ? 0 : result.iterations + 1;
  }

  bool
  RelaxationMonitor::record(const unsigned int         k,
                            const double               energy,
                            const std::vector<double> &gradient,
                            const double               step,
                            const unsigned int         evaluations,
                            const std::vector<double> &x,
                            const char                *converged_reason)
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
    const bool done = stops(k, energy, max_force, converged_reason);
    previous_energy = energy;
    // Frames of valid states only: every frame interval, and the last state.
    if (!result.diverged && rules.on_frame && rules.frame_interval > 0 && (k % rules.frame_interval == 0 || done))
      rules.on_frame(k, x);
    if (!result.diverged && rules.on_checkpoint && rules.checkpoint_due && rules.checkpoint_due(k, done))
      rules.on_checkpoint(save(energy, gradient, x, done));
    return done;
  }

  bool
  RelaxationMonitor::stops(const unsigned int k, const double energy, const double max_force,
                           const char *converged_reason)
  {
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
    else if (converged_reason)
      result.converged = true, result.reason = converged_reason, done = true;
    else if (k >= rules.max_iterations)
      result.reason = iteration_cap_reason, done = true;
    else if (stagnated(energy))
      result.reason = "no energy decrease in " + std::to_string(stagnation_window) +
                      " iterations: at round-off level, the force tolerance is too small",
      done = true;
    return done;
  }

  RelaxationState
  RelaxationMonitor::save(const double energy, const std::vector<double> &gradient,
                          const std::vector<double> &x, const bool done) const
  {
    RelaxationState state;
    state.x        = x;
    state.gradient = gradient;
    state.energy   = energy;
    state.result   = result;
    state.monitor  = {previous_energy, best_energy, initial_energy, double(iterations_without_gain),
                      done ? 1. : 0.};
    for (const auto &[name, save] : save_memory)
      save(state.memory[name]);
    return state;
  }

  namespace
  {
    const char *const state_magic = "topofem-relaxation-state 1";
  }

  std::vector<double>
  history_to_vector(const std::vector<IterationRecord> &history)
  {
    std::vector<double> v;
    for (const IterationRecord &r : history)
      v.insert(v.end(), {double(r.iteration), r.energy, r.max_force, r.step, double(r.evaluations), r.seconds});
    return v;
  }

  std::vector<IterationRecord>
  history_from_vector(const std::vector<double> &h)
  {
    std::vector<IterationRecord> history;
    for (std::size_t i = 0; i + 5 < h.size(); i += 6)
      history.push_back({static_cast<unsigned int>(h[i]), h[i + 1], h[i + 2], h[i + 3],
                         static_cast<unsigned int>(h[i + 4]), h[i + 5]});
    return history;
  }

  void
  RelaxationState::write(std::ostream &out) const
  {
    NamedVectors entries = {{"x", x}, {"gradient", gradient}, {"monitor", monitor}};
    entries["result"] = {energy, result.converged ? 1. : 0., result.diverged ? 1. : 0., double(result.iterations),
                         double(result.evaluations), result.energy, result.max_force, result.seconds};
    entries["history"] = history_to_vector(result.history);
    // The stop reason as character codes (a name cannot hold line breaks safely).
    entries["reason"].assign(result.reason.begin(), result.reason.end());
    for (const auto &[name, values] : memory)
      entries["memory " + name] = values;
    write_named_vectors(out, state_magic, entries);
  }

  void
  RelaxationState::read(std::istream &in, const std::string &file)
  {
    const NamedVectors entries = read_named_vectors(in, state_magic, file);
    x                  = named_vector(entries, "x", file);
    gradient           = named_vector(entries, "gradient", file);
    monitor            = named_vector(entries, "monitor", file);
    const auto &r      = named_vector(entries, "result", file, 8);
    const auto &h      = named_vector(entries, "history", file, 6);
    const auto &reason = named_vector(entries, "reason", file);
    if (r.size() != 8 || x.size() != gradient.size())
      throw std::runtime_error(file + ": inconsistent relaxation state");
    energy             = r[0];
    result.converged   = r[1] != 0.;
    result.diverged    = r[2] != 0.;
    result.iterations  = static_cast<unsigned int>(r[3]);
    result.evaluations = static_cast<unsigned int>(r[4]);
    result.energy      = r[5];
    result.max_force   = r[6];
    result.seconds     = r[7];
    result.reason.assign(reason.begin(), reason.end());
    result.history = history_from_vector(h);
    memory.clear();
    for (const auto &[name, values] : entries)
      if (name.rfind("memory ", 0) == 0)
        memory[name.substr(7)] = values;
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
