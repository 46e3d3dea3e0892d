#pragma once
// Relaxers: minimisers of an Objective, chosen by name in the scene
// (`Spring lattice/Relaxer/Method`). All share the stopping rules (max nodal
// force, relative energy change, iteration cap) and record a convergence history.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/registry.h>
#include <topofem/spring_lattice/energy.h>

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace topofem::spring_lattice
{
  struct IterationRecord
  {
    unsigned int iteration;
    double       energy;
    double       max_force;
    double       step; // the step length |x_k - x_k-1|
    unsigned int evaluations;
    double       seconds;
  };

  struct RelaxationResult
  {
    bool                         converged = false;
    bool                         diverged  = false; // non-finite, or the energy grew 1e6-fold: no valid shape
    std::string                  reason;
    unsigned int                 iterations  = 0;
    unsigned int                 evaluations = 0;
    double                       energy      = 0.;
    double                       max_force   = 0.;
    double                       seconds     = 0.;
    std::vector<IterationRecord> history; // entry 0 is the initial state
  };

  // Iteration records as 6 doubles each, and back (checkpoints).
  std::vector<double>
  history_to_vector(const std::vector<IterationRecord> &history);
  std::vector<IterationRecord>
  history_from_vector(const std::vector<double> &values);

  // A relaxation between two iterations, complete enough to continue it
  // exactly (checkpoints): the iterate with its energy and gradient, the
  // result so far, the monitor's bookkeeping and the relaxer's own memory
  // (L-BFGS pairs, FIRE velocity and step, ...) under the names the relaxer
  // registered with RelaxationMonitor::keep().
  struct RelaxationState
  {
    std::vector<double>                        x, gradient;
    double                                     energy = 0.;
    RelaxationResult                           result;
    std::vector<double>                        monitor; // previous and best energy, initial energy, window
    std::map<std::string, std::vector<double>> memory;

    // Binary, exact: the doubles as stored. read() throws std::runtime_error
    // naming the file on anything malformed.
    void
    write(std::ostream &out) const;
    void
    read(std::istream &in, const std::string &file);
  };

  struct StoppingRules
  {
    unsigned int max_iterations   = 100000;
    double       force_tolerance  = 1e-8; // stop when max_i |dE/dx_i| <= this
    double       energy_tolerance = 0.;   // stop when |E_k - E_k-1| <= this |E_k| (0: off)
    // Called every `frame_interval` iterations (0: never) with the iteration and x.
    unsigned int                                                  frame_interval = 0;
    std::function<void(unsigned int, const std::vector<double> &)> on_frame;
    // Checkpoints: after each recorded iteration k, on_checkpoint(state) is
    // called if checkpoint_due(k, done) says so (done: a stopping rule holds).
    std::function<bool(unsigned int, bool)>        checkpoint_due;
    std::function<void(const RelaxationState &)> on_checkpoint;
    // If set, the relaxation continues from this state instead of starting at x.
    const RelaxationState *resume = nullptr;
  };

  class Relaxer
  {
  public:
    virtual ~Relaxer() = default;

    // Reads the relaxer's own subsection; `prm` is inside "Spring lattice/Relaxer".
    virtual void
    parse_parameters(dealii::ParameterHandler &prm) = 0;

    // Physical time per iteration for relaxers that follow a dynamics
    // (overdamped: dt); 0 for minimisers, whose iterations have no time.
    virtual double
    time_per_iteration() const
    {
      return 0.;
    }

    // Minimises the objective starting from x (overwritten by the result).
    virtual RelaxationResult
    minimize(const Objective &objective, std::vector<double> &x, const StoppingRules &rules) const = 0;
  };

  using RelaxerRegistry = Registry<Relaxer>;

  // Shared bookkeeping of the relaxers: history, timing, stopping tests.
  class RelaxationMonitor
  {
  public:
    RelaxationMonitor(const StoppingRules &rules, RelaxationResult &result);

    // Registers a part of the relaxer's memory, saved in checkpoints and
    // restored by begin(); call before begin().
    void
    keep(const std::string &name, double &value);
    void
    keep(const std::string &name, unsigned int &value);
    void
    keep(const std::string &name, std::vector<double> &values);
    void
    keep(const std::string &name, std::vector<std::vector<double>> &values);

    // Starts the relaxation: evaluates energy and gradient (rigid motion
    // removed) at x and records iteration 0, or restores x, energy, gradient,
    // evaluations and the registered memory from the rules' resume state.
    // Returns the next iteration to take, or 0 if a stopping rule holds
    // already (result is then final).
    unsigned int
    begin(const Objective &f, std::vector<double> &x, double &energy, std::vector<double> &gradient,
          unsigned int &evaluations);

    // Records iteration k; returns true if a stopping rule holds (result is
    // then final). `converged_reason`, if given, is a relaxer's own
    // convergence test that held at k.
    bool
    record(unsigned int k, double energy, const std::vector<double> &gradient, double step,
           unsigned int evaluations, const std::vector<double> &x, const char *converged_reason = nullptr);

    // Ends the run without convergence (e.g. a failed line search).
    void
    stop(const std::string &reason);

    // Stops (without convergence) after this many iterations in which the
    // lowest energy so far did not drop by more than 1e-14 of itself: the
    // force tolerance is then below what double precision resolves.
    static constexpr unsigned int stagnation_window = 500;

    static constexpr const char *iteration_cap_reason = "iteration cap reached";

  private:
    bool
    stagnated(double energy);

    // The stopping rules at the last recorded iteration (sets result.reason).
    bool
    stops(unsigned int k, double energy, double max_force, const char *converged_reason);

    RelaxationState
    save(double energy, const std::vector<double> &gradient, const std::vector<double> &x,
         bool done) const;

    std::map<std::string, std::function<void(std::vector<double> &)>>       save_memory;
    std::map<std::string, std::function<void(const std::vector<double> &)>> restore_memory;

    const StoppingRules &rules;
    RelaxationResult    &result;
    double               start;
    double               previous_energy;
    double               best_energy;
    double               initial_energy = 0;
    unsigned int         iterations_without_gain = 0;
  };

  // One explicit move of the dynamics relaxers: x += h v, then the energy and
  // its gradient (rigid motion removed) at the new x; counts the evaluation
  // and returns the length of the move.
  double
  move_and_evaluate(const Objective &f, std::vector<double> &x, const std::vector<double> &v, double h,
                    double &energy, std::vector<double> &gradient, unsigned int &evaluations);
} // namespace topofem::spring_lattice

#define TOPOFEM_REGISTER_RELAXER(...) \
  TOPOFEM_REGISTER(topofem::spring_lattice::RelaxerRegistry, __VA_ARGS__)
