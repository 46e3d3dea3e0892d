#pragma once
// Frank elastic energy density of a polarity field p, pointwise (physics.md §1):
//   2D: f = Ks/2 |grad p|^2 + (Kb - Ks)/2 (d_x p_y - d_y p_x)^2
//   3D: f = Ks/2 (div p)^2 + Kt/2 (p . curl p)^2 + Kb/2 |p x curl p|^2, evaluated as
//       Ks/2 (div p)^2 + Kb/2 |curl p|^2 + (Kt - Kb)/2 (p . curl p)^2 (equal at |p| = 1)
// with its partial derivatives df/dp and P = df/d(grad p), P[a][b] = df/d(d_b p_a)
// (deal.II's gradient layout, grad p[a][b] = d_b p_a). The molecular field is
// h = -df/dp + div P; the Ericksen stress is sigma_e[a][b] = -P[g][b] d_a p_g.
#include <deal.II/base/tensor.h>

namespace topofem
{
  template <int dim>
  struct FrankElasticity
  {
    double splay = 1, twist = 1, bend = 1; // Ks, Kt, Kb

    struct Derivatives
    {
      double                 energy_density = 0;
      dealii::Tensor<1, dim> d_p;      // df/dp
      dealii::Tensor<2, dim> d_grad_p; // P
    };

    // True when f depends on grad p only, quadratically (then h is linear in p).
    bool
    is_quadratic() const
    {
      return dim == 2 || twist == bend;
    }

    Derivatives
    evaluate(const dealii::Tensor<1, dim> &p, const dealii::Tensor<2, dim> &grad_p) const
    {
      Derivatives d;
      if constexpr (dim == 2)
        {
          const double curl = grad_p[1][0] - grad_p[0][1];
          d.energy_density  = 0.5 * splay * scalar_product(grad_p, grad_p) + 0.5 * (bend - splay) * curl * curl;
          d.d_grad_p        = splay * grad_p;
          d.d_grad_p[1][0] += (bend - splay) * curl;
          d.d_grad_p[0][1] -= (bend - splay) * curl;
        }
      else
        {
          // Ks/2 (div p)^2 + Kb/2 |curl p|^2 + (Kt - Kb)/2 (p . curl p)^2: equal to
          // physics.md's form at |p| = 1 (|p x c|^2 = |p|^2 |c|^2 - (p.c)^2) and
          // quadratic in grad p when Kt = Kb (then exactly the implicit operator);
          // physics.md's form has Kb |p|^2 |curl p|^2, whose derivative Kb |curl p|^2 p
          // is extrapolated in the IMEX step and makes it stiff wherever p bends.
          const double                 divergence = trace(grad_p);
          const dealii::Tensor<1, dim> curl       = curl_of(grad_p);
          const double                 twist_rate = p * curl;
          d.energy_density = 0.5 * splay * divergence * divergence + 0.5 * bend * (curl * curl) +
                             0.5 * (twist - bend) * twist_rate * twist_rate;
          d.d_p = (twist - bend) * twist_rate * curl;
          // df/d(curl p), then through curl_i = eps_ijk d_j p_k.
          const dealii::Tensor<1, dim> d_curl = bend * curl + (twist - bend) * twist_rate * p;
          for (unsigned int k = 0; k < dim; ++k)
            d.d_grad_p[k][k] = splay * divergence;
          add_curl_transpose(d_curl, d.d_grad_p);
        }
      return d;
    }

    // The symmetric bilinear form of the implicit part of the elastic operator,
    // a(p, phi) = sum over quadrature of the second variation of a quadratic
    // energy: exact in 2D and, in 3D, Ks div div + max(Kt, Kb) curl.curl (the
    // rest of the 3D energy is treated explicitly). Returns P for a given grad.
    dealii::Tensor<2, dim>
    implicit_flux(const dealii::Tensor<2, dim> &grad) const
    {
      dealii::Tensor<2, dim> flux;
      if constexpr (dim == 2)
        {
          const double curl = grad[1][0] - grad[0][1];
          flux              = splay * grad;
          flux[1][0] += (bend - splay) * curl;
          flux[0][1] -= (bend - splay) * curl;
        }
      else
        {
          const double divergence = trace(grad);
          for (unsigned int k = 0; k < dim; ++k)
            flux[k][k] = splay * divergence;
          add_curl_transpose(std::max(twist, bend) * curl_of(grad), flux);
        }
      return flux;
    }

    // Largest elastic constant: sets the stiffness of the relaxation.
    double
    largest_constant() const
    {
      return dim == 2 ? std::max(splay, bend) : std::max({splay, twist, bend});
    }

  private:
    static dealii::Tensor<1, dim>
    curl_of(const dealii::Tensor<2, dim> &grad)
    {
      dealii::Tensor<1, dim> c;
      if constexpr (dim == 3)
        {
          c[0] = grad[2][1] - grad[1][2];
          c[1] = grad[0][2] - grad[2][0];
          c[2] = grad[1][0] - grad[0][1];
        }
      return c;
    }
    // flux[k][j] += g_i eps_ijk (the adjoint of grad -> curl).
    static void
    add_curl_transpose(const dealii::Tensor<1, dim> &g, dealii::Tensor<2, dim> &flux)
    {
      if constexpr (dim == 3)
        {
          flux[2][1] += g[0];
          flux[1][2] -= g[0];
          flux[0][2] += g[1];
          flux[2][0] -= g[1];
          flux[1][0] += g[2];
          flux[0][1] -= g[2];
        }
    }
  };
} // namespace topofem
