#pragma once
// Exact Stokes solutions for convergence studies (verification.md §B), chosen by
// name: velocity and pressure (dim + 1 components) with exact gradients, and the
// body force that makes them solve -div(2 eta eps(u)) + grad p = f, div u = 0
// for a constant viscosity eta.
#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>

#include <topofem/core/registry.h>

#include <set>
#include <string>

namespace topofem
{
  template <int dim>
  class ExactStokesSolution : public dealii::Function<dim>
  {
  public:
    ExactStokesSolution()
      : dealii::Function<dim>(dim + 1)
    {}

    virtual dealii::Tensor<1, dim>
    body_force(const dealii::Point<dim> &x, double viscosity) const = 0;

    // (2 eta eps(u) - p I) n
    dealii::Tensor<1, dim>
    traction(const dealii::Point<dim> &x, const dealii::Tensor<1, dim> &normal, double viscosity) const
    {
      dealii::Tensor<2, dim> grad;
      for (unsigned int c = 0; c < dim; ++c)
        grad[c] = this->gradient(x, c);
      const dealii::Tensor<2, dim> stress =
        viscosity * (grad + dealii::transpose(grad)) -
        this->value(x, dim) * dealii::unit_symmetric_tensor<dim>();
      return stress * normal;
    }
  };

  template <int dim>
  using ExactSolutionRegistry = Registry<ExactStokesSolution<dim>>;

  // Names registered in 2D or 3D, for the parameter's pattern.
  std::string
  exact_solution_names();
} // namespace topofem
