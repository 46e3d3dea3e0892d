#pragma once
// Passive relaxation of the vertex model: gradient descent on W with a
// backtracking (Armijo) line search. Every accepted iterate lowers W by at least
// 1e-4 s |g|^2, so the descent is guaranteed; the step s grows by 1.5 after an
// acceptance and halves on each rejection. With the sphere constraint the
// gradient is projected on the tangent planes and iterates are retracted onto
// the sphere (radial projection). W is not differentiable where a bond has
// length 0, so a tissue under tension needs T1 transitions while it relaxes:
// with bond_cutoff > 0 the relaxer returns when a bond gets shorter, and the
// caller exchanges it and continues.

#include <topofem/vertex_model/t1.h>
#include <topofem/vertex_model/t2.h>
#include <topofem/vertex_model/work_function.h>

#include <functional>

namespace topofem::vertex_model
{
  struct RelaxationParameters
  {
    unsigned int max_iterations     = 10000;
    double       gradient_tolerance = 1e-8; // stop when max_m |g_m| is below
    double       initial_step       = 0.1;
    double       sphere_radius      = 0;    // > 0: junctions constrained to this sphere
    double       bond_cutoff        = 0;    // > 0: stop as soon as a bond is shorter (for a T1)
    double       t2_area            = 0;    // > 0: stop when a triangle is smaller (relax_tissue: T2)
  };

  struct RelaxationResult
  {
    unsigned int iterations     = 0;
    double       initial_energy = 0, energy = 0, gradient_norm = 0;
    bool         converged      = false;
    bool         short_bond     = false; // stopped because a bond fell below bond_cutoff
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
