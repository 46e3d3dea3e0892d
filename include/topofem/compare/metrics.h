#pragma once
// How far two sampled fields are apart, with the differences that are not
// differences removed first: a constant (a pressure defined up to a
// constant), a global sign (a polarity convention), or, for point sets that
// describe a shape, a rigid motion (translation and rotation).
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace topofem::compare
{
  struct FieldDifference
  {
    std::size_t n_points = 0;
    // sqrt(sum |a - b|^2 / sum |b|^2): b is the reference (the FEM side).
    double relative_l2 = 0;
    // max |a - b| over the points (Euclidean over the components), and that
    // divided by max |b|.
    double max_abs      = 0;
    double max_relative = 0;
    // What was removed: the constant subtracted from a minus that from b
    // (per component), and the sign applied to a.
    std::vector<double> offset;
    int                 sign = 1;
  };

  struct DifferenceOptions
  {
    bool up_to_constant = false; // subtract each side's mean, per component
    bool up_to_sign     = false; // compare a with -a too, keep the closer
  };

  // a, b: point-major values with n_components each, at the same points.
  // difference (if not null) receives a - b after the removals.
  FieldDifference
  compare_fields(const std::vector<double> &a,
                 const std::vector<double> &b,
                 unsigned int               n_components,
                 const DifferenceOptions   &options    = {},
                 std::vector<double>       *difference = nullptr);

  // The rigid motion x -> R x + t that best maps `moving` onto `fixed` in the
  // least-squares sense (Kabsch: SVD of the cross-covariance, det R = +1).
  struct RigidMotion
  {
    dealii::Tensor<2, 3> rotation;
    dealii::Tensor<1, 3> translation;

    dealii::Point<3>
    operator()(const dealii::Point<3> &x) const
    {
      return dealii::Point<3>(rotation * x + translation);
    }
  };

  RigidMotion
  best_rigid_motion(const std::vector<dealii::Point<3>> &moving, const std::vector<dealii::Point<3>> &fixed);

  // Applies best_rigid_motion to `moving` in place and returns it.
  RigidMotion
  remove_rigid_motion(std::vector<dealii::Point<3>> &moving, const std::vector<dealii::Point<3>> &fixed);
} // namespace topofem::compare
