// Differences on constructed data: a relative L2 difference of a known size;
// a pressure shifted by a constant is identical up to the constant (and the
// constant is reported), while without the removal the difference is the
// constant's size; a sign flip is removed only when asked; the max difference
// and its relative value. Rigid motion: a point set rotated and translated by
// a known motion is recovered to round-off (rotation, translation, residual);
// a mirror image is not a rigid motion (det R = +1 is kept), so a residual stays.

#include <deal.II/physics/transformations.h>

#include <topofem/compare/metrics.h>

#include "check.h"

#include <random>

using namespace topofem::compare;
using namespace compare_test;

int
main()
{
  std::mt19937                     random(11);
  std::uniform_real_distribution<> u(-1, 1);

  // A 2-component field f at 500 points and a = f (1 + 0.01): relative L2 0.01 exactly.
  std::vector<double> f(1000), a(1000);
  for (std::size_t i = 0; i < f.size(); ++i)
    {
      f[i] = u(random);
      a[i] = 1.01 * f[i];
    }
  const FieldDifference scaled = compare_fields(a, f, 2);
  check_close(scaled.relative_l2, 0.01, 1e-14, "a = 1.01 f: relative L2 difference");
  check_close(scaled.max_relative, 0.01, 1e-14, "a = 1.01 f: max difference / max |f|");

  // Pressure up to a constant: p + 3.7 against p with zero mean... and not zero mean.
  std::vector<double> p(400), shifted(400);
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      p[i]       = 2 + std::sin(0.1 * i) + 0.3 * u(random);
      shifted[i] = p[i] + 3.7;
    }
  std::vector<double>   d;
  const FieldDifference removed = compare_fields(shifted, p, 1, {true, false}, &d);
  double                max_d   = 0;
  for (double x : d)
    max_d = std::max(max_d, std::abs(x));
  check(removed.relative_l2 < 1e-14 && removed.max_abs < 1e-14 && max_d < 1e-14 &&
          std::abs(removed.offset[0] - 3.7) < 1e-13,
        "p + 3.7 against p up to a constant: difference " + std::to_string(removed.relative_l2) +
          ", offset removed " + std::to_string(removed.offset[0]));
  const FieldDifference kept = compare_fields(shifted, p, 1);
  double                p2 = 0;
  for (double x : p)
    p2 += x * x;
  check_close(kept.relative_l2, 3.7 * std::sqrt(p.size() / p2), 1e-12,
              "p + 3.7 against p as is: relative L2 = 3.7 / rms(p)");
  check_close(kept.max_abs, 3.7, 1e-12, "p + 3.7 against p as is: max difference 3.7");

  // Sign convention.
  std::vector<double> minus(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    minus[i] = -f[i];
  const FieldDifference flipped = compare_fields(minus, f, 2, {false, true});
  check(flipped.relative_l2 == 0 && flipped.sign == -1, "-f against f up to sign: zero, sign -1");
  check_close(compare_fields(minus, f, 2).relative_l2, 2, 1e-14, "-f against f as is: relative L2 2");
  check_close(compare_fields(a, f, 2, {false, true}).relative_l2, 0.01, 1e-14,
              "1.01 f against f up to sign: the sign stays (+1)");

  // Rigid motion: rotation by 0.7 about the axis (1, 2, -0.5), translation (3, -1, 2).
  std::vector<dealii::Point<3>> shape(300), moved(300), mirrored(300);
  const dealii::Tensor<1, 3>    axis = dealii::Tensor<1, 3>({1.0, 2.0, -0.5}) / std::sqrt(5.25);
  const dealii::Tensor<2, 3>    R    = dealii::Physics::Transformations::Rotations::rotation_matrix_3d(axis, 0.7);
  const dealii::Tensor<1, 3>    t({3.0, -1.0, 2.0});
  for (std::size_t i = 0; i < shape.size(); ++i)
    {
      shape[i]    = dealii::Point<3>(2 * u(random), u(random), 0.5 * u(random));
      moved[i]    = dealii::Point<3>(R * shape[i] + t);
      mirrored[i] = dealii::Point<3>(-shape[i][0], shape[i][1], shape[i][2]);
    }
  std::vector<dealii::Point<3>> back   = moved;
  const RigidMotion             motion = remove_rigid_motion(back, shape);
  double                        residual = 0;
  for (std::size_t i = 0; i < shape.size(); ++i)
    residual = std::max(residual, back[i].distance(shape[i]));
  check(residual < 1e-12 && (motion.rotation * R - dealii::unit_symmetric_tensor<3>()).norm() < 1e-12 &&
          (motion.translation + motion.rotation * t).norm() < 1e-12,
        "rotated and translated shape: the inverse motion recovered, residual " + std::to_string(residual));
  std::vector<dealii::Point<3>> mirror = mirrored;
  const RigidMotion             m      = remove_rigid_motion(mirror, shape);
  double                        mirror_residual = 0;
  for (std::size_t i = 0; i < shape.size(); ++i)
    mirror_residual = std::max(mirror_residual, mirror[i].distance(shape[i]));
  check(std::abs(dealii::determinant(m.rotation) - 1) < 1e-12 && mirror_residual > 0.1,
        "mirror image: det R = +1 kept, residual " + std::to_string(mirror_residual) + " stays");

  std::cout << (failures == 0 ? "all passed" : std::to_string(failures) + " failed") << std::endl;
  return failures == 0 ? 0 : 1;
}
