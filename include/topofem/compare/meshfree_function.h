#pragma once
// A field of a meshfree frame as a deal.II Function, so that it can be
// interpolated onto a finite element space (VectorTools::interpolate): the
// start of a TopoFEM run from a TopoSPAM snapshot, or a comparison from the
// same state. Scattered-data interpolation by moving least squares: at x, the
// complete polynomial of degree 2 that fits the `n_neighbours` nearest
// particles in the least-squares sense with Gaussian weights
// exp(-(r/h)^2), h the distance to the farthest of them, evaluated at x. It
// reproduces quadratic fields exactly and converges at third order on
// quasi-uniform particles. Periodic directions use the particles' periodic
// images (the period is the given box, e.g. [0, 10) for TopoSPAM).
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/function.h>

#include <topofem/compare/particle_data.h>

#include <array>
#include <memory>

namespace topofem::compare
{
  template <int dim>
  class MeshfreeFunction : public dealii::Function<dim>
  {
  public:
    // The first `n_components` components of the point field `field` (a
    // DataError if the frame has no such field). periodic[d]: direction d is
    // periodic with the period of `box`.
    MeshfreeFunction(const ParticleData              &frame,
                     const std::string               &field,
                     unsigned int                     n_components,
                     const dealii::BoundingBox<dim>  &box,
                     const std::array<bool, dim>     &periodic,
                     unsigned int                     n_neighbours = 3 * (dim + 1) * (dim + 2) / 2);
    ~MeshfreeFunction() override;

    double
    value(const dealii::Point<dim> &x, unsigned int component = 0) const override;

    void
    vector_value(const dealii::Point<dim> &x, dealii::Vector<double> &values) const override;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace topofem::compare
