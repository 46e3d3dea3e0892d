#pragma once
// Relaxers: minimisers of an Objective, chosen by name in the scene
// (`Spring lattice/Relaxer/Method`). All share the stopping rules (max nodal
// force, relative energy change, iteration cap) and record a convergence history.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/registry.h>
#include <topofem/spring_lattice/energy.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace topofem::spring_lattice
{
  struct StoppingRules
  {
    unsigned int max_iterations   = 100000;
    double       force_tolerance  = 1e-8; // stop when max_i |dE/dx_i| <= this
    double       energy_tolerance = 0.;   // stop when |E_k - E_k-1| <= this |E_k| (0: off)
    // Called every `frame_interval` iterations (0: never) with the iteration and x.
    unsigned int                                                  frame_interval = 0;
    std::function<void(unsigned int, const std::vector<double> &)> on_frame;
  };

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

    // Records iteration k; returns true if a stopping rule holds (result is then final).
    bool
    record(unsigned int k, double energy, const std::vector<double> &gradient, double step,
           unsigned int evaluations, const std::vector<double> &x);

    // Ends the run without convergence (e.g. a failed line search).
    void
    stop(const std::string &reason);

    // Stops (without convergence) after this many iterations in which the
    // lowest energy so far did not drop by more than 1e-14 of itself: the
    // force tolerance is then below what double precision resolves.
    static constexpr unsigned int stagnation_window = 500;

  private:
    bool
    stagnated(double energy);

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
