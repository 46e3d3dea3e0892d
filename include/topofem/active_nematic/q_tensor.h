#pragma once
// The nematic order tensor Q (symmetric, traceless) in coordinates: Q = sum_a
// q_a E_a with an orthonormal basis E_a of the symmetric traceless tensors
// (E_a : E_b = delta_ab), 2 components in 2D, 5 in 3D. Then tr Q^2 = |q|^2 and
// the one-constant elastic energy L/2 |grad Q|^2 = L/2 |grad q|^2, so the FE
// field is a plain vector field of n_components(dim) scalars.
//
// Landau-de Gennes bulk energy f = A/2 tr Q^2 + B/3 tr Q^3 + C/4 (tr Q^2)^2
// (tr Q^3 = 0 in 2D); for a uniaxial Q = S (n n - I/d) its minimum is at
//   2D: S_eq = sqrt(-2 A / C)                          (A < 0),
//   3D: S_eq = (-B + sqrt(B^2 - 24 A C)) / (4 C)        (B^2 > 24 A C).
//
// Beris-Edwards co-rotation and flow alignment, with W_ij = d_j v_i,
// D = sym W, Omega = skew W, Qt = Q + I/d:
//   S(W, Q) = xi (D Qt + Qt D) - 2 xi Qt (Q : W) + Omega Q - Q Omega,
// which is symmetric and traceless for div v = 0. The reversible stress is its
// adjoint, sigma_rev : W = -H : S(W, Q) for every W, so that flow coupling
// exchanges energy without creating it:
//   sigma_rev = -xi (Qt H + H Qt) + 2 xi (Q : H) Q - (H Q - Q H).
// (The standard form has 2 xi (Q : H) Qt; the difference is isotropic and
// absorbed in the pressure.)
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cmath>

namespace topofem
{
  namespace nematic
  {
    template <int dim>
    constexpr unsigned int
    n_components()
    {
      return dim == 2 ? 2 : 5;
    }

    // The orthonormal basis E_a.
    template <int dim>
    inline const std::array<dealii::Tensor<2, dim>, n_components<dim>()> &
    basis()
    {
      static const std::array<dealii::Tensor<2, dim>, n_components<dim>()> E = [] {
        std::array<dealii::Tensor<2, dim>, n_components<dim>()> e;
        const double r2 = 1 / std::sqrt(2.0);
        e[0][0][0] = r2;
        e[0][1][1] = -r2;
        if constexpr (dim == 2)
          {
            e[1][0][1] = e[1][1][0] = r2;
          }
        else
          {
            const double r6 = 1 / std::sqrt(6.0);
            e[1][0][0] = e[1][1][1] = -r6;
            e[1][2][2]              = 2 * r6;
            e[2][0][1] = e[2][1][0] = r2;
            e[3][0][2] = e[3][2][0] = r2;
            e[4][1][2] = e[4][2][1] = r2;
          }
        return e;
      }();
      return E;
    }

    template <int dim, typename Coordinates>
    inline dealii::Tensor<2, dim>
    tensor(const Coordinates &q)
    {
      dealii::Tensor<2, dim> Q;
      for (unsigned int a = 0; a < n_components<dim>(); ++a)
        Q += q[a] * basis<dim>()[a];
      return Q;
    }

    template <int dim>
    inline std::array<double, n_components<dim>()>
    coordinates(const dealii::Tensor<2, dim> &Q)
    {
      std::array<double, n_components<dim>()> q;
      for (unsigned int a = 0; a < n_components<dim>(); ++a)
        q[a] = scalar_product(Q, basis<dim>()[a]);
      return q;
    }

    // Q = S (n n - I/d) for a unit director n.
    template <int dim>
    inline dealii::Tensor<2, dim>
    uniaxial(const double S, const dealii::Tensor<1, dim> &n)
    {
      return S * (dealii::outer_product(n, n) - dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()) / dim);
    }

    // The scalar order S of a uniaxial Q with the same tr Q^2: 2D tr Q^2 = S^2/2,
    // 3D tr Q^2 = 2 S^2/3.
    template <int dim>
    inline double
    scalar_order(const double trace_Q2)
    {
      return std::sqrt(trace_Q2 * (dim == 2 ? 2.0 : 1.5));
    }

    struct LandauDeGennes
    {
      double A = -1, B = 0, C = 1;

      template <int dim>
      double
      energy_density(const dealii::Tensor<2, dim> &Q) const
      {
        const double q2 = scalar_product(Q, Q);
        double       f  = 0.5 * A * q2 + 0.25 * C * q2 * q2;
        if (dim == 3 && B != 0)
          f += B / 3 * trace(Q * Q * Q);
        return f;
      }
      // df/dQ projected onto the symmetric traceless tensors.
      template <int dim>
      dealii::Tensor<2, dim>
      derivative(const dealii::Tensor<2, dim> &Q) const
      {
        const double           q2 = scalar_product(Q, Q);
        dealii::Tensor<2, dim> g  = (A + C * q2) * Q;
        if (dim == 3 && B != 0)
          g += B * (Q * Q - trace(Q * Q) / dim * dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()));
        return g;
      }
      // The equilibrium scalar order S_eq (0 in the isotropic phase).
      template <int dim>
      double
      equilibrium_order() const
      {
        if (dim == 2)
          return A < 0 ? std::sqrt(-2 * A / C) : 0.;
        const double discriminant = B * B - 24 * A * C;
        if (discriminant < 0)
          return 0;
        const double S = (-B + std::sqrt(discriminant)) / (4 * C);
        // The nematic branch is a minimum below the isotropic one only if f(S) < 0.
        const double f = A * S * S / 3 + 2 * B * S * S * S / 27 + C * S * S * S * S / 9;
        return S > 0 && f < 0 ? S : 0.;
      }
      // A bound of the curvature of f near the equilibrium (2D: f'' = -2A at
      // S_eq), the default implicit stabilisation of the bulk term.
      double
      stiffness() const
      {
        return 2 * std::abs(A) + std::abs(B) * std::sqrt(std::abs(A / C));
      }
    };

    // S(W, Q) of the header.
    template <int dim>
    inline dealii::Tensor<2, dim>
    corotation(const dealii::Tensor<2, dim> &W, const dealii::Tensor<2, dim> &Q, const double xi)
    {
      const dealii::Tensor<2, dim> D     = 0.5 * (W + transpose(W));
      const dealii::Tensor<2, dim> Omega = 0.5 * (W - transpose(W));
      dealii::Tensor<2, dim>       S     = Omega * Q - Q * Omega;
      if (xi != 0)
        {
          const dealii::Tensor<2, dim> Qt = Q + dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()) / dim;
          S += xi * (D * Qt + Qt * D) - 2 * xi * scalar_product(Q, W) * Qt;
        }
      return S;
    }

    // sigma_rev of the header: the adjoint of corotation() (sigma_rev : W = -H : S(W, Q)).
    template <int dim>
    inline dealii::Tensor<2, dim>
    reversible_stress(const dealii::Tensor<2, dim> &H, const dealii::Tensor<2, dim> &Q, const double xi)
    {
      dealii::Tensor<2, dim> sigma = Q * H - H * Q;
      if (xi != 0)
        {
          const dealii::Tensor<2, dim> Qt = Q + dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()) / dim;
          sigma += -xi * (Qt * H + H * Qt) + 2 * xi * scalar_product(Q, H) * Q;
        }
      return sigma;
    }
  } // namespace nematic
} // namespace topofem
