// Every registered exact Stokes solution must be one: its gradient matches finite
// differences of its values, div u = 0, and -eta Laplace(u) + grad p equals its
// body force (second derivatives by finite differences of the exact gradient).
#include <topofem/stokes/exact_solution.h>

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace topofem;

template <int dim>
int
check_all()
{
  int failures = 0;
  const double eta = 1.7, h = 1e-5;
  for (const auto &[name, part] : ExactSolutionRegistry<dim>::all())
    {
      const auto u = part.create();
      double worst_gradient = 0, worst_divergence = 0, worst_momentum = 0;
      // Sample points inside every domain the solutions are meant for, away from r = 0.
      for (const double a : {0.23, 0.41, 0.67})
        for (const double b : {0.29, 0.55, 0.81})
          {
            Point<dim> x;
            x[0] = a;
            x[1] = b;
            if (dim == 3)
              x[dim - 1] = 0.5 * (a + b);
            if (name == "L-shape corner")
              x[0] = -x[0]; // second quadrant: inside the L
            double divergence = 0;
            for (unsigned int c = 0; c < dim; ++c)
              divergence += u->gradient(x, c)[c];
            worst_divergence = std::max(worst_divergence, std::abs(divergence));
            for (unsigned int c = 0; c <= dim; ++c)
              for (unsigned int d = 0; d < dim; ++d)
                {
                  Point<dim> xp = x, xm = x;
                  xp[d] += h;
                  xm[d] -= h;
                  const double fd = (u->value(xp, c) - u->value(xm, c)) / (2 * h);
                  worst_gradient  = std::max(worst_gradient, std::abs(fd - u->gradient(x, c)[d]));
                }
            const Tensor<1, dim> f = u->body_force(x, eta);
            for (unsigned int c = 0; c < dim; ++c)
              {
                double laplacian = 0;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    Point<dim> xp = x, xm = x;
                    xp[d] += h;
                    xm[d] -= h;
                    laplacian += (u->gradient(xp, c)[d] - u->gradient(xm, c)[d]) / (2 * h);
                  }
                const double residual = -eta * laplacian + u->gradient(x, dim)[c] - f[c];
                worst_momentum        = std::max(worst_momentum, std::abs(residual));
              }
          }
      const bool ok = worst_gradient < 1e-6 && worst_divergence < 1e-12 && worst_momentum < 1e-5;
      std::cout << dim << "D " << name << ": gradient " << worst_gradient << ", div u "
                << worst_divergence << ", momentum residual " << worst_momentum << (ok ? "" : "  FAILED")
                << std::endl;
      failures += ok ? 0 : 1;
    }
  return failures;
}

int
main()
{
  const int failures = check_all<2>() + check_all<3>();
  std::cout << (failures == 0 ? "all exact solutions verified" : "some exact solutions are wrong") << std::endl;
  return failures == 0 ? 0 : 1;
}
