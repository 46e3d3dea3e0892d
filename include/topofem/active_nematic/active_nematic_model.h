#pragma once
// `set Model = active nematic`: Beris-Edwards Q-tensor hydrodynamics of an
// active (or passive) nematic in 2D and 3D, on the Taylor-Hood Stokes core.
//
//   d_t Q + (v.grad) Q - S(grad v, Q) = Gamma H,
//   H = -dF/dQ,  F = int A/2 tr Q^2 + B/3 tr Q^3 + C/4 (tr Q^2)^2
//                   + L1/2 |grad Q|^2 + L2/2 |div Q|^2  (+ weak anchoring),
//   -div(2 eta D(v)) + grad Pi = div(sigma_rev - zeta Q) - (grad Q)^T : H,  div v = 0,
//
// with S and sigma_rev of q_tensor.h (sigma_rev the adjoint of S) and the
// Ericksen stress as the body force -(grad Q)^T : H (its divergence up to a
// gradient absorbed in Pi). Discretisation: Q in the coordinates q_a of an
// orthonormal basis of symmetric traceless tensors, continuous Q(k) elements;
// H is the L2 projection of -dF/dq onto the same space (including the
// boundary flux on anchored boundaries), so that (H, d_t q) is exactly
// -dF_h/dt and the semi-discrete energy balance
//   dF/dt = -Gamma |H|^2 - 2 eta |D|^2 + zeta int Q : grad v
// holds on periodic domains. Time: SBDF2 (variable step) with the elasticity
// and a stabilising multiple of the mass matrix implicit, the bulk terms,
// transport, co-rotation and the flow (solved at the start of each step)
// extrapolated.
#include <topofem/core/model.h>

#include <memory>

namespace topofem
{
  template <int dim>
  std::unique_ptr<Model>
  create_active_nematic_model();
} // namespace topofem
