#pragma once
// Passive relaxation of the vertex model: descent on W with a backtracking
// (Armijo) line search, along -g (gradient descent) or along the L-BFGS
// direction (limited-memory quasi-Newton, two-loop recursion). Every accepted
// iterate lowers W by at least 1e-4 s |g.d|, so the descent is guaranteed.
// Gradient descent: the step s grows by 1.5 after an acceptance and halves on
// each rejection. L-BFGS tries s = 1 first; a direction that is not a descent
// direction, or whose line search fails, is replaced by -g (memory cleared). With the sphere constraint the
// gradient is projected on the tangent planes and iterates are retracted onto
// the sphere (radial projection). W is not differentiable where a bond has
// length 0, so a tissue under tension needs T1 transitions while it relaxes:
// with bond_cutoff > 0 the relaxer returns when a bond gets shorter, and the
// caller exchanges it and continues.

#include <topofem/vertex_model/t1.h>
#include <topofem/vertex_model/t2.h>
#include <topofem/vertex_model/work_function.h>

#include <functional>
#include <vector>

namespace topofem::vertex_model
{
  enum class RelaxationMethod
  {
    gradient_descent,
    lbfgs
  };

  // Why relax() returned.
  enum class RelaxationStop
  {
    converged,      // max |g| below the tolerance
    iterations,     // the iteration budget is spent
    short_bond,     // a bond below bond_cutoff (or a triangle below t2_area): T1/T2 due
    no_descent,     // no step lowers W (a minimum at round-off, or at a kink of W)
    folding         // every descent step folds a cell (the line search was cut by the fold guard)
  };

  struct RelaxationParameters
  {
    RelaxationMethod method         = RelaxationMethod::gradient_descent;
    unsigned int     lbfgs_memory   = 10;
    unsigned int max_iterations     = 10000;
    double       gradient_tolerance = 1e-8; // stop when max_m |g_m| is below
    double       initial_step       = 0.1;
    double       sphere_radius      = 0;    // > 0: junctions constrained to this sphere
    double       bond_cutoff        = 0;    // > 0: stop as soon as a bond is shorter (for a T1)
    double       t2_area            = 0;    // > 0: stop when a triangle is smaller (relax_tissue: T2)
    std::vector<unsigned int> fixed_junctions;  // held in place (relax() only), e.g. a bond's ends
  };

  struct RelaxationResult
  {
    unsigned int iterations     = 0;
    double       initial_energy = 0, energy = 0, gradient_norm = 0;
    bool         converged      = false;
    bool         short_bond     = false; // stopped because a bond fell below bond_cutoff
    RelaxationStop stop         = RelaxationStop::iterations; // of the last round
    unsigned int t1_transitions = 0;     // relax_tissue only
    unsigned int t2_transitions = 0;     // relax_tissue only
  };

  // Relaxes x in place; `monitor(iteration, energy, gradient_norm)` is called
  // after every accepted iterate if given.
  RelaxationResult
  relax(const Network                                          &network,
        std::vector<Vec3>                                      &x,
        const MechanicalParameters                             &mechanics,
        const RelaxationParameters                             &parameters,
        const std::function<void(unsigned int, double, double)> &monitor = {});

  // Relaxes a whole tissue (its mesh positions), with T1 transitions on bonds
  // shorter than t1->cutoff if t1 is given and T2 transitions of triangles
  // smaller than parameters.t2_area if > 0: rounds of relax() separated by
  // perform_t1_transitions() and perform_t2_transitions().
  // parameters.max_iterations bounds the total.
  RelaxationResult
  relax_tissue(Tissue                                                 &tissue,
               const MechanicalParameters                             &mechanics,
               const RelaxationParameters                             &parameters,
               const T1Parameters                                     *t1,
               const std::function<void(unsigned int, double, double)> &monitor = {});
} // namespace topofem::vertex_model
