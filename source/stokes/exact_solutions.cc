#include <topofem/stokes/exact_solution.h>

#include <cmath>

namespace topofem
{
  using namespace dealii;

  std::string
  exact_solution_names()
  {
    std::set<std::string> names;
    for (const auto &[name, part] : ExactSolutionRegistry<2>::all())
      names.insert(name);
    for (const auto &[name, part] : ExactSolutionRegistry<3>::all())
      names.insert(name);
    std::string s;
    for (const auto &n : names)
      s += "|" + n;
    return s;
  }

  namespace
  {
    // deal.II step-56 (2D): u = (sin pi x, -pi y cos pi x), p = sin pi x cos pi y.
    // 3D: u = (2 sin pi x, -pi y cos pi x, -pi z cos pi x), p = sin pi x cos pi y sin pi z.
    template <int dim>
    class Step56 : public ExactStokesSolution<dim>
    {
    public:
      double
      value(const Point<dim> &x, const unsigned int c) const override
      {
        const double pi = M_PI, s = std::sin(pi * x[0]), co = std::cos(pi * x[0]);
        if (dim == 2)
          return c == 0 ? s : c == 1 ? -pi * x[1] * co : s * std::cos(pi * x[1]);
        return c == 0 ? 2 * s : c == 1 ? -pi * x[1] * co : c == 2 ? -pi * x[dim - 1] * co
                                                     : s * std::cos(pi * x[1]) * std::sin(pi * x[dim - 1]);
      }

      Tensor<1, dim>
      gradient(const Point<dim> &x, const unsigned int c) const override
      {
        const double   pi = M_PI, s = std::sin(pi * x[0]), co = std::cos(pi * x[0]);
        Tensor<1, dim> g;
        if (c == 0)
          g[0] = (dim == 2 ? 1 : 2) * pi * co;
        else if (c < dim)
          {
            g[0] = pi * pi * x[c] * s;
            g[c] = -pi * co;
          }
        else
          {
            const double cy = std::cos(pi * x[1]), sy = std::sin(pi * x[1]);
            const double sz = dim == 3 ? std::sin(pi * x[dim - 1]) : 1.0;
            g[0]            = pi * co * cy * sz;
            g[1]            = -pi * s * sy * sz;
            if (dim == 3)
              g[dim - 1] = pi * s * cy * std::cos(pi * x[dim - 1]);
          }
        return g;
      }

      Tensor<1, dim>
      body_force(const Point<dim> &x, const double eta) const override
      {
        // f = -eta Laplace(u) + grad p (u is divergence free).
        const double   pi = M_PI, s = std::sin(pi * x[0]), co = std::cos(pi * x[0]);
        Tensor<1, dim> f;
        f[0] = (dim == 2 ? 1 : 2) * eta * pi * pi * s;
        for (unsigned int c = 1; c < dim; ++c)
          f[c] = -eta * pi * pi * pi * x[c] * co;
        return f + this->gradient(x, dim);
      }
    };

    // u = curl psi, psi = x^2(1-x)^2 y^2(1-y)^2 on the unit square; p = x^3 + y^3 - 1/2.
    class StreamFunction : public ExactStokesSolution<2>
    {
      static double g(double s) { return s * s * (1 - s) * (1 - s); }
      static double g1(double s) { return 2 * s * (1 - s) * (1 - 2 * s); }
      static double g2(double s) { return 2 * (1 - 6 * s + 6 * s * s); }
      static double g3(double s) { return 12 * (2 * s - 1); }

    public:
      double
      value(const Point<2> &x, const unsigned int c) const override
      {
        return c == 0 ? g(x[0]) * g1(x[1]) : c == 1 ? -g1(x[0]) * g(x[1]) : x[0] * x[0] * x[0] + x[1] * x[1] * x[1] - 0.5;
      }

      Tensor<1, 2>
      gradient(const Point<2> &x, const unsigned int c) const override
      {
        if (c == 0)
          return Tensor<1, 2>({g1(x[0]) * g1(x[1]), g(x[0]) * g2(x[1])});
        if (c == 1)
          return Tensor<1, 2>({-g2(x[0]) * g(x[1]), -g1(x[0]) * g1(x[1])});
        return Tensor<1, 2>({3 * x[0] * x[0], 3 * x[1] * x[1]});
      }

      Tensor<1, 2>
      body_force(const Point<2> &x, const double eta) const override
      {
        const double lap_u = g2(x[0]) * g1(x[1]) + g(x[0]) * g3(x[1]);
        const double lap_v = -(g3(x[0]) * g(x[1]) + g1(x[0]) * g2(x[1]));
        return Tensor<1, 2>({-eta * lap_u + 3 * x[0] * x[0], -eta * lap_v + 3 * x[1] * x[1]});
      }
    };

    // Plane Poiseuille flow between walls y = 0 and y = 1: u = (y(1-y), 0[, 0]),
    // p = -2 eta x (+ const). Exact in Q2/Q1.
    template <int dim>
    class Poiseuille : public ExactStokesSolution<dim>
    {
    public:
      double
      value(const Point<dim> &x, const unsigned int c) const override
      {
        return c == 0 ? x[1] * (1 - x[1]) : c == dim ? -2 * x[0] : 0;
      }
      Tensor<1, dim>
      gradient(const Point<dim> &x, const unsigned int c) const override
      {
        Tensor<1, dim> g;
        if (c == 0)
          g[1] = 1 - 2 * x[1];
        if (c == dim)
          g[0] = -2;
        return g;
      }
      Tensor<1, dim>
      body_force(const Point<dim> &, const double eta) const override
      {
        // -eta u'' + dp/dx = 2 eta - 2 = 0 only for eta = 1; carry the rest as a force.
        Tensor<1, dim> f;
        f[0] = 2 * eta - 2;
        return f;
      }
    };

    // Poiseuille flow with Navier slip on the walls, (sigma n)_t = -beta v_t with
    // beta = eta = 1: u = (y(1-y) + 1, 0), p = -2x. At y = 0, eta u' = 1 = beta u;
    // at y = 1, -eta u' = 1 = beta u. Exact in Q2/Q1.
    class SlipPoiseuille : public Poiseuille<2>
    {
    public:
      double
      value(const Point<2> &x, const unsigned int c) const override
      {
        return Poiseuille<2>::value(x, c) + (c == 0 ? 1 : 0);
      }
    };

    // Plane Couette flow: u = (y, 0[, 0]), p = 0.
    template <int dim>
    class Couette : public ExactStokesSolution<dim>
    {
    public:
      double
      value(const Point<dim> &x, const unsigned int c) const override
      {
        return c == 0 ? x[1] : 0;
      }
      Tensor<1, dim>
      gradient(const Point<dim> &, const unsigned int c) const override
      {
        Tensor<1, dim> g;
        if (c == 0)
          g[1] = 1;
        return g;
      }
      Tensor<1, dim>
      body_force(const Point<dim> &, double) const override
      {
        return Tensor<1, dim>();
      }
    };

    // Taylor–Couette flow about the origin: v_theta = a r + b/r with a = b = 1,
    // i.e. u = (1 + 1/r^2)(-y, x); p = 0. Solves Stokes with f = 0 in any annulus.
    class TaylorCouette : public ExactStokesSolution<2>
    {
    public:
      double
      value(const Point<2> &x, const unsigned int c) const override
      {
        const double w = 1 + 1 / x.norm_square();
        return c == 0 ? -w * x[1] : c == 1 ? w * x[0] : 0;
      }
      Tensor<1, 2>
      gradient(const Point<2> &x, const unsigned int c) const override
      {
        const double r2 = x.norm_square(), w = 1 + 1 / r2;
        // d w / d x_i = -2 x_i / r^4
        const Tensor<1, 2> dw({-2 * x[0] / (r2 * r2), -2 * x[1] / (r2 * r2)});
        if (c == 0)
          return Tensor<1, 2>({-dw[0] * x[1], -dw[1] * x[1] - w});
        if (c == 1)
          return Tensor<1, 2>({dw[0] * x[0] + w, dw[1] * x[0]});
        return Tensor<1, 2>();
      }
      Tensor<1, 2>
      body_force(const Point<2> &, double) const override
      {
        return Tensor<1, 2>();
      }
    };

    // The corner singularity of Stokes flow in the L-shape (-1,1)^2 \ [0,1)x(-1,0]
    // (Verfürth's benchmark): with omega = 3pi/2 and alpha = 0.544483736782464,
    //   u = r^alpha ((1+alpha) sin(phi) psi + cos(phi) psi', -(1+alpha) cos(phi) psi + sin(phi) psi'),
    //   p = -r^(alpha-1) ((1+alpha)^2 psi' + psi''') / (1 - alpha),
    //   psi(phi) = sin((1+alpha)phi) cos(alpha omega)/(1+alpha) - cos((1+alpha)phi)
    //             - sin((1-alpha)phi) cos(alpha omega)/(1-alpha) + cos((1-alpha)phi),
    // phi in [0, 3pi/2] measured from the positive x axis; f = 0. u is in H^{1+alpha}.
    class LShapeCorner : public ExactStokesSolution<2>
    {
      static constexpr double alpha = 0.544483736782464;
      static constexpr double omega = 3 * M_PI / 2;

      static double
      angle(const Point<2> &x)
      {
        double phi = std::atan2(x[1], x[0]);
        if (phi < -M_PI / 2 + 1e-14) // the removed quadrant's edge and below map to [3pi/2, 2pi)
          phi += 2 * M_PI;
        return phi < 0 ? phi + 2 * M_PI : phi;
      }

      // psi and its first three derivatives
      static void
      psi(const double phi, double (&d)[4])
      {
        const double a = alpha, c = std::cos(a * omega);
        const double sp = std::sin((1 + a) * phi), cp = std::cos((1 + a) * phi);
        const double sm = std::sin((1 - a) * phi), cm = std::cos((1 - a) * phi);
        d[0] = sp * c / (1 + a) - cp - sm * c / (1 - a) + cm;
        d[1] = cp * c + (1 + a) * sp - cm * c - (1 - a) * sm;
        d[2] = -(1 + a) * sp * c + (1 + a) * (1 + a) * cp + (1 - a) * sm * c - (1 - a) * (1 - a) * cm;
        d[3] = -(1 + a) * (1 + a) * cp * c - (1 + a) * (1 + a) * (1 + a) * sp +
               (1 - a) * (1 - a) * cm * c + (1 - a) * (1 - a) * (1 - a) * sm;
      }

      // u_r and u_phi in polar components: u = r^a ( (1+a) psi e_r ... ) -- derived
      // from the Cartesian form above; values computed directly in Cartesian form.
      static void
      velocity(const Point<2> &x, double &u0, double &u1)
      {
        const double r = x.norm(), phi = angle(x);
        double       d[4];
        psi(phi, d);
        const double ra = std::pow(r, alpha);
        u0              = ra * ((1 + alpha) * std::sin(phi) * d[0] + std::cos(phi) * d[1]);
        u1              = ra * (-(1 + alpha) * std::cos(phi) * d[0] + std::sin(phi) * d[1]);
      }

    public:
      double
      value(const Point<2> &x, const unsigned int c) const override
      {
        const double r = x.norm();
        if (r < 1e-300)
          return 0;
        if (c == 2)
          {
            double d[4];
            psi(angle(x), d);
            return -std::pow(r, alpha - 1) * ((1 + alpha) * (1 + alpha) * d[1] + d[3]) / (1 - alpha);
          }
        double u0, u1;
        velocity(x, u0, u1);
        return c == 0 ? u0 : u1;
      }

      Tensor<1, 2>
      gradient(const Point<2> &x, const unsigned int c) const override
      {
        // Polar derivatives: d/dr and (1/r) d/dphi of the Cartesian components.
        const double r = x.norm();
        if (r < 1e-300)
          return Tensor<1, 2>();
        const double phi = angle(x), s = std::sin(phi), co = std::cos(phi);
        double       d[4];
        psi(phi, d);
        const double ra = std::pow(r, alpha);
        double       f, dfdphi; // component = r^a f(phi) (velocity) or r^(a-1) f(phi) (pressure)
        double       power = alpha;
        if (c == 0)
          {
            f      = (1 + alpha) * s * d[0] + co * d[1];
            dfdphi = (1 + alpha) * (co * d[0] + s * d[1]) - s * d[1] + co * d[2];
          }
        else if (c == 1)
          {
            f      = -(1 + alpha) * co * d[0] + s * d[1];
            dfdphi = (1 + alpha) * (s * d[0] - co * d[1]) + co * d[1] + s * d[2];
          }
        else
          {
            // p = -r^(a-1) ((1+a)^2 psi' + psi''')/(1-a); psi'''' = derivative of d[3]
            const double a = alpha, cw = std::cos(a * omega);
            const double sp = std::sin((1 + a) * phi), cp = std::cos((1 + a) * phi);
            const double sm = std::sin((1 - a) * phi), cm = std::cos((1 - a) * phi);
            const double d4 = std::pow(1 + a, 3) * sp * cw - std::pow(1 + a, 4) * cp -
                              std::pow(1 - a, 3) * sm * cw + std::pow(1 - a, 4) * cm;
            f      = -((1 + a) * (1 + a) * d[1] + d[3]) / (1 - a);
            dfdphi = -((1 + a) * (1 + a) * d[2] + d4) / (1 - a);
            power  = alpha - 1;
          }
        const double rp      = std::pow(r, power);
        const double d_dr    = power * rp / r * f;
        const double d_dphi  = rp * dfdphi / r; // (1/r) d/dphi
        (void)ra;
        return Tensor<1, 2>({co * d_dr - s * d_dphi, s * d_dr + co * d_dphi});
      }

      // Zero for eta = 1; for another viscosity -eta Laplace(u) + grad p = (1 - eta) grad p,
      // since Laplace(u) = grad p.
      Tensor<1, 2>
      body_force(const Point<2> &x, const double eta) const override
      {
        return (1 - eta) * gradient(x, 2);
      }
    };

    template <int dim>
    std::unique_ptr<ExactStokesSolution<dim>>
    make_step56()
    {
      return std::make_unique<Step56<dim>>();
    }
  } // namespace
} // namespace topofem

using namespace topofem;
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "step-56", "deal.II step-56: u = (sin pi x, -pi y cos pi x), p = sin pi x cos pi y.",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new Step56<2>()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<3>, "step-56", "deal.II step-56 in 3D: u = (2 sin pi x, -pi y cos pi x, -pi z cos pi x), p = sin pi x cos pi y sin pi z.",
                 [] { return std::unique_ptr<ExactStokesSolution<3>>(new Step56<3>()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "stream function", "u = curl psi, psi = x^2(1-x)^2 y^2(1-y)^2, p = x^3 + y^3 - 1/2 (unit square).",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new StreamFunction()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "Poiseuille", "u = (y(1-y), 0), p = -2x: plane Poiseuille flow, exact in Q2/Q1.",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new Poiseuille<2>()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "Navier-slip Poiseuille",
                 "u = (y(1-y) + 1, 0), p = -2x: plane Poiseuille flow with Navier slip on the walls y = 0, 1 "
                 "(Slip friction coefficient = 1, Viscosity = 1), exact in Q2/Q1.",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new SlipPoiseuille()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<3>, "Poiseuille", "u = (y(1-y), 0, 0), p = -2x: plane Poiseuille flow, exact in Q2/Q1.",
                 [] { return std::unique_ptr<ExactStokesSolution<3>>(new Poiseuille<3>()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "Couette", "u = (y, 0), p = 0: plane Couette flow.",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new Couette<2>()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<3>, "Couette", "u = (y, 0, 0), p = 0: plane Couette flow.",
                 [] { return std::unique_ptr<ExactStokesSolution<3>>(new Couette<3>()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "Taylor-Couette", "v_theta = r + 1/r about the origin, p = 0 (annulus).",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new TaylorCouette()); })
TOPOFEM_REGISTER(ExactSolutionRegistry<2>, "L-shape corner", "Verfuerth's corner singularity (alpha = 0.5445) on the L-shape mesh source.",
                 [] { return std::unique_ptr<ExactStokesSolution<2>>(new LShapeCorner()); })
