// Checkpoints of the relaxers (issue 9): for every relaxer, a relaxation
// interrupted at iteration k, its state written to a file and read back, and
// continued from there, takes exactly the steps of the uninterrupted one
// (bit for bit: every iterate, energy, force and evaluation count). A
// relaxation stopped by the iteration cap continues when the cap is raised,
// again bit for bit, and one stopped by convergence does not move.
#include "model_driver.h"
#include "test_tools.h"

#include <sstream>

using namespace lattice_test;

namespace
{
  Prepared
  dome(const std::string &relaxer_settings)
  {
    return prepare(dome_scene("0.25", "1e-9", relaxer_settings));
  }

  RelaxationState
  through_file(const RelaxationState &state)
  {
    std::stringstream file;
    state.write(file);
    RelaxationState read;
    read.read(file, "test state");
    return read;
  }

  // Same iterates, energies, forces, steps and evaluation counts (not seconds).
  bool
  same_histories(const std::vector<IterationRecord> &a, const std::vector<IterationRecord> &b)
  {
    if (a.size() != b.size())
      return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].iteration != b[i].iteration || a[i].energy != b[i].energy || a[i].max_force != b[i].max_force ||
          a[i].step != b[i].step || a[i].evaluations != b[i].evaluations)
        return false;
    return true;
  }
} // namespace

int
main()
{
  const std::vector<std::pair<std::string, std::string>> relaxers = {
    {"lbfgs", "set Method = lbfgs\nsubsection L-BFGS\nset Memory = 4\nend"},
    {"gradient descent", "set Method = gradient descent"},
    {"fire", "set Method = fire"},
    {"overdamped", "set Method = overdamped\nsubsection Overdamped\nset Time step = 0.05\nend"},
    {"kelvin-voigt",
     "set Method = kelvin-voigt\nsubsection Kelvin-Voigt\nset Time step = 0.05\nset Spring viscosity = 0.2\nend"},
  };
  const unsigned int cap = 60, interrupt = 23;
  for (const auto &[name, settings] : relaxers)
    {
      Prepared     s = dome(settings);
      SpringEnergy energy(s.lattice, true);
      StoppingRules rules = s.model->stopping_rules();
      rules.max_iterations = cap;

      std::vector<double> uninterrupted = s.x0;
      const auto          reference     = s.model->relaxer().minimize(energy, uninterrupted, rules);

      // The same run, checkpointed at `interrupt` (it runs on; only the state is kept).
      std::optional<RelaxationState> saved;
      StoppingRules                   checkpointing = rules;
      checkpointing.checkpoint_due = [&](unsigned int k, bool) { return k == interrupt; };
      checkpointing.on_checkpoint  = [&](const RelaxationState &state) { saved = through_file(state); };
      std::vector<double> y = s.x0;
      const auto checkpointed = s.model->relaxer().minimize(energy, y, checkpointing);
      check(name + ": checkpointing does not change the run",
            y == uninterrupted && same_histories(checkpointed.history, reference.history));
      check(name + ": the state was saved at iteration " + std::to_string(interrupt),
            saved && saved->result.iterations == interrupt);
      if (!saved)
        continue;

      StoppingRules resuming = rules;
      resuming.resume        = &*saved;
      std::vector<double> z(s.x0.size(), 0.); // overwritten by the state
      const auto          resumed = s.model->relaxer().minimize(energy, z, resuming);
      check(name + ": resumed at " + std::to_string(interrupt) + ", the iterates of the uninterrupted run to " +
              std::to_string(resumed.iterations) + " (bit for bit)",
            z == uninterrupted && resumed.iterations == reference.iterations &&
              same_histories(resumed.history, reference.history) && resumed.reason == reference.reason);

      // Stopped by the cap at `cap`; raised to 2 cap, it continues as a run to 2 cap would.
      if (reference.reason == RelaxationMonitor::iteration_cap_reason)
        {
          std::optional<RelaxationState> at_cap;
          StoppingRules                   final_state = rules;
          final_state.checkpoint_due = [](unsigned int, bool done) { return done; };
          final_state.on_checkpoint  = [&](const RelaxationState &state) { at_cap = through_file(state); };
          std::vector<double> w = s.x0;
          s.model->relaxer().minimize(energy, w, final_state);
          StoppingRules longer = rules;
          longer.max_iterations = 2 * cap;
          std::vector<double> direct = s.x0;
          const auto          full   = s.model->relaxer().minimize(energy, direct, longer);
          longer.resume = &*at_cap;
          std::vector<double> continued(s.x0.size());
          const auto          more = s.model->relaxer().minimize(energy, continued, longer);
          check(name + ": stopped by the cap at " + std::to_string(cap) + ", raised to " +
                  std::to_string(2 * cap) + ": the run to " + std::to_string(full.iterations) + " (bit for bit)",
                continued == direct && same_histories(more.history, full.history));
          // The same cap: nothing more to do.
          StoppingRules same = rules;
          same.resume        = &*at_cap;
          std::vector<double> still(s.x0.size());
          const auto          again = s.model->relaxer().minimize(energy, still, same);
          check(name + ": resumed at the cap, no further iteration",
                again.iterations == cap && still == uninterrupted && again.history.size() == cap + 1);
        }
      else
        check(name + ": stops by the cap (" + reference.reason + ")", false);
    }

  // A state of another relaxer is refused, naming what is missing.
  {
    Prepared            s = dome("set Method = lbfgs");
    SpringEnergy        energy(s.lattice, true);
    StoppingRules       rules = s.model->stopping_rules();
    RelaxationState     fire_state;
    rules.max_iterations = 5;
    Prepared            f = dome("set Method = fire");
    StoppingRules       fire_rules = rules;
    fire_rules.checkpoint_due = [](unsigned int k, bool) { return k == 3; };
    fire_rules.on_checkpoint  = [&](const RelaxationState &state) { fire_state = through_file(state); };
    std::vector<double> y = f.x0;
    f.model->relaxer().minimize(energy, y, fire_rules);
    rules.resume = &fire_state;
    std::string message;
    try
      {
        s.model->relaxer().minimize(energy, y, rules);
      }
    catch (const std::runtime_error &e)
      {
        message = e.what();
      }
    check("a FIRE state given to L-BFGS is refused (" + message + ")", message.find("written by another") != std::string::npos);
    // A truncated file is refused, naming the file.
    std::stringstream file;
    fire_state.write(file);
    std::stringstream truncated(file.str().substr(0, file.str().size() / 2));
    message.clear();
    try
      {
        RelaxationState r;
        r.read(truncated, "state.bin");
      }
    catch (const std::runtime_error &e)
      {
        message = e.what();
      }
    check("a truncated state is refused (" + message + ")", message.find("state.bin") != std::string::npos);
    // A corrupt length (4e9 doubles) is refused at the end of the file, without allocating 32 GB.
    std::string corrupt = file.str();
    const auto  at      = corrupt.find("\ngradient\n") + 10;
    corrupt.replace(at, corrupt.find('\n', at) - at, "4000000000");
    std::stringstream corrupt_file(corrupt);
    message.clear();
    try
      {
        RelaxationState r;
        r.read(corrupt_file, "state.bin");
      }
    catch (const std::runtime_error &e)
      {
        message = e.what();
      }
    check("a state with a corrupt length is refused (" + message + ")",
          message.find("state.bin: entry 'gradient' is truncated") != std::string::npos);
  }
  return result();
}
