#pragma once
// `set Model = active fluid`: the active polar fluid of physics.md §1.
//
// Discretisation. The polarity p is a continuous Q(k) vector field; the
// molecular field h = -dF/dp is its L2 projection onto the same space (mixed
// form, with the boundary flux on anchored boundaries and the weak-anchoring
// energy included), so that h is exactly the discrete variational derivative
// of the discrete Frank energy. At a given p, velocity and pressure solve the
// Taylor-Hood Stokes problem with the anisotropic viscosity gamma nu^2 (q:eps)q
// in the operator and every other stress (active -zeta_eff dmu q,
// flow-alignment, antisymmetric, Ericksen) on the right-hand side; the
// Ericksen stress enters as the body force -(grad p)^T h (its divergence up to
// a gradient absorbed in the pressure), which makes the semi-discrete energy
// balance exact on periodic domains. Then p advances by
//   d_t p = -(v.grad)p - w.p + (I - p p/|p|^2)(h/gamma - nu u.p),
// the unit-length form of the polarity equation (the Lagrange multiplier
// h_par cancels), with |p| restored at the nodes after each step. Defect
// cores: an initial defect on a node sets p = 0 there; where |p| < 1/2 the
// relaxational terms (and their stresses) are weighted by 4|p|^2, nodes with
// |p| < 1/2 are not renormalised, and the projector uses max(|p|^2, 1e-12):
// a core stays a core, and nothing divides by zero.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/model.h>

namespace topofem
{
  template <int dim>
  std::unique_ptr<Model>
  create_active_fluid_model();
} // namespace topofem
