#include <deal.II/lac/lapack_full_matrix.h>

#include <topofem/compare/metrics.h>
#include <topofem/compare/particle_data.h>

#include <cmath>

namespace topofem::compare
{
  namespace
  {
    std::vector<double>
    component_means(const std::vector<double> &v, unsigned int n_components)
    {
      std::vector<double> mean(n_components, 0.0);
      const std::size_t   n = v.size() / n_components;
      for (std::size_t i = 0; i < n; ++i)
        for (unsigned int c = 0; c < n_components; ++c)
          mean[c] += v[i * n_components + c] / n;
      return mean;
    }
  } // namespace

  FieldDifference
  compare_fields(const std::vector<double> &a_in,
                 const std::vector<double> &b_in,
                 const unsigned int         n_components,
                 const DifferenceOptions   &options,
                 std::vector<double>       *difference)
  {
    if (a_in.size() != b_in.size() || n_components == 0 || a_in.size() % n_components != 0)
      throw DataError("compare_fields: the two fields are not sampled at the same points");
    std::vector<double> a = a_in, b = b_in;
    FieldDifference     result;
    result.n_points = a.size() / n_components;
    result.offset.assign(n_components, 0.0);
    if (options.up_to_constant && result.n_points > 0)
      {
        const auto ma = component_means(a, n_components), mb = component_means(b, n_components);
        for (std::size_t i = 0; i < a.size(); ++i)
          {
            a[i] -= ma[i % n_components];
            b[i] -= mb[i % n_components];
          }
        for (unsigned int c = 0; c < n_components; ++c)
          result.offset[c] = ma[c] - mb[c];
      }
    if (options.up_to_sign)
      {
        double plus = 0, minus = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
          {
            plus += (a[i] - b[i]) * (a[i] - b[i]);
            minus += (a[i] + b[i]) * (a[i] + b[i]);
          }
        if (minus < plus)
          {
            result.sign = -1;
            for (double &x : a)
              x = -x;
          }
      }

    double sum_d2 = 0, sum_b2 = 0, max_b = 0;
    if (difference)
      difference->resize(a.size());
    for (std::size_t i = 0; i < result.n_points; ++i)
      {
        double d2 = 0, b2 = 0;
        for (unsigned int c = 0; c < n_components; ++c)
          {
            const std::size_t k = i * n_components + c;
            const double      d = a[k] - b[k];
            d2 += d * d;
            b2 += b[k] * b[k];
            if (difference)
              (*difference)[k] = d;
          }
        sum_d2 += d2;
        sum_b2 += b2;
        result.max_abs = std::max(result.max_abs, std::sqrt(d2));
        max_b          = std::max(max_b, std::sqrt(b2));
      }
    // A zero reference: the relative numbers are infinite unless a is zero too.
    const double inf    = std::numeric_limits<double>::infinity();
    result.relative_l2  = sum_b2 > 0 ? std::sqrt(sum_d2 / sum_b2) : (sum_d2 > 0 ? inf : 0.0);
    result.max_relative = max_b > 0 ? result.max_abs / max_b : (result.max_abs > 0 ? inf : 0.0);
    return result;
  }

  RigidMotion
  best_rigid_motion(const std::vector<dealii::Point<3>> &moving, const std::vector<dealii::Point<3>> &fixed)
  {
    if (moving.size() != fixed.size() || moving.empty())
      throw DataError("best_rigid_motion: the point sets differ in size (" + std::to_string(moving.size()) +
                      " and " + std::to_string(fixed.size()) + " points)");
    dealii::Point<3> cm, cf;
    for (std::size_t i = 0; i < moving.size(); ++i)
      {
        cm += moving[i] / double(moving.size());
        cf += fixed[i] / double(fixed.size());
      }
    // Cross-covariance H = sum (m - cm)(f - cf)^T = U S V^T; R = V diag(1, 1, det) U^T.
    dealii::LAPACKFullMatrix<double> H(3, 3);
    for (std::size_t i = 0; i < moving.size(); ++i)
      for (unsigned int r = 0; r < 3; ++r)
        for (unsigned int c = 0; c < 3; ++c)
          H(r, c) += (moving[i][r] - cm[r]) * (fixed[i][c] - cf[c]);
    H.compute_svd();
    const dealii::LAPACKFullMatrix<double> &U = H.get_svd_u(), &Vt = H.get_svd_vt();
    dealii::Tensor<2, 3>                    u, v;
    for (unsigned int r = 0; r < 3; ++r)
      for (unsigned int c = 0; c < 3; ++c)
        {
          u[r][c] = U(r, c);
          v[r][c] = Vt(c, r);
        }
    dealii::Tensor<2, 3> flip = dealii::unit_symmetric_tensor<3>();
    flip[2][2]               = dealii::determinant(v * dealii::transpose(u)) < 0 ? -1 : 1;
    RigidMotion motion;
    motion.rotation    = v * flip * dealii::transpose(u);
    motion.translation = cf - motion.rotation * cm;
    return motion;
  }

  RigidMotion
  remove_rigid_motion(std::vector<dealii::Point<3>> &moving, const std::vector<dealii::Point<3>> &fixed)
  {
    const RigidMotion motion = best_rigid_motion(moving, fixed);
    for (auto &x : moving)
      x = motion(x);
    return motion;
  }
} // namespace topofem::compare
