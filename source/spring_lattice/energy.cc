#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <topofem/spring_lattice/energy.h>

#include <cmath>
#include <limits>
#include <limits>

namespace topofem::spring_lattice
{
  SpringEnergy::SpringEnergy(const Lattice &lattice, const bool pin_rigid_modes)
    : n_nodes(lattice.n_nodes())
    , pin_rigid_modes(pin_rigid_modes)
  {
    for (const Spring &s : lattice.springs)
      {
        node_i.push_back(s.i);
        node_j.push_back(s.j);
        stiffness.push_back(s.stiffness);
        rest_length.push_back(s.rest_length);
      }
  }

  double
  SpringEnergy::value_and_gradient(const std::vector<double> &x, std::vector<double> &g) const
  {
    g.assign(x.size(), 0.);
    double energy = 0.;
    const std::size_t n_springs = node_i.size();
    for (std::size_t s = 0; s < n_springs; ++s)
      {
        const double *xi = &x[3 * node_i[s]], *xj = &x[3 * node_j[s]];
        const double  d0 = xj[0] - xi[0], d1 = xj[1] - xi[1], d2 = xj[2] - xi[2];
        const double  l  = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
        const double  stretch = l - rest_length[s];
        energy += 0.5 * stiffness[s] * stretch * stretch;
        // dE/dx_j = k (l - l0) d / l; a zero-length spring has no direction
        // and, at l = 0 <= l0, pushes nowhere in particular: skip its force.
        if (l > 0.)
          {
            const double f = stiffness[s] * stretch / l;
            double      *gi = &g[3 * node_i[s]], *gj = &g[3 * node_j[s]];
            gj[0] += f * d0, gj[1] += f * d1, gj[2] += f * d2;
            gi[0] -= f * d0, gi[1] -= f * d1, gi[2] -= f * d2;
          }
      }
    return energy;
  }

  void
  SpringEnergy::remove_rigid_motion(const std::vector<double> &x, std::vector<double> &d) const
  {
    if (pin_rigid_modes)
      project_out_rigid_motion(x, d);
  }

  double
  max_nodal_norm(const std::vector<double> &g)
  {
    double m = 0.;
    for (std::size_t i = 0; i + 2 < g.size(); i += 3)
      {
        const double squared = g[i] * g[i] + g[i + 1] * g[i + 1] + g[i + 2] * g[i + 2];
        if (!std::isfinite(squared)) // NaN would be skipped by std::max
          return std::numeric_limits<double>::infinity();
        m = std::max(m, squared);
      }
    return std::sqrt(m);
  }

  std::vector<double>
  flatten(const std::vector<Vec3> &p)
  {
    std::vector<double> x(3 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      for (unsigned int d = 0; d < 3; ++d)
        x[3 * i + d] = p[i][d];
    return x;
  }

  std::vector<Vec3>
  unflatten(const std::vector<double> &x)
  {
    std::vector<Vec3> p(x.size() / 3);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (unsigned int d = 0; d < 3; ++d)
        p[i][d] = x[3 * i + d];
    return p;
  }

  void
  project_out_rigid_motion(const std::vector<double> &x, std::vector<double> &v)
  {
    const std::size_t n = x.size() / 3;
    if (n == 0)
      return;
    // Translation: remove the mean.
    Vec3 mean_v, centroid;
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        mean_v[d] += v[3 * i + d] / n, centroid[d] += x[3 * i + d] / n;
    // Rotation: v_rot(i) = w x r_i with r_i = x_i - centroid; the L2 projection
    // solves I w = sum r_i x v_i with the inertia tensor I = sum (|r|^2 1 - r r^T).
    dealii::Tensor<2, 3> inertia;
    Vec3                 moment;
    for (std::size_t i = 0; i < n; ++i)
      {
        Vec3 r, vi;
        for (unsigned int d = 0; d < 3; ++d)
          r[d] = x[3 * i + d] - centroid[d], vi[d] = v[3 * i + d] - mean_v[d];
        moment += dealii::cross_product_3d(r, vi);
        const double r2 = r * r;
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            inertia[a][b] += (a == b ? r2 : 0.) - r[a] * r[b];
      }
    // The inertia tensor is singular only for collinear points (the rotation
    // about their line moves nothing): use a pseudo-inverse via a regularised solve.
    const double trace = dealii::trace(inertia);
    Vec3         w;
    if (trace > 0.)
      {
        for (unsigned int a = 0; a < 3; ++a)
          inertia[a][a] += 1e-12 * trace;
        w = dealii::invert(inertia) * moment;
      }
    for (std::size_t i = 0; i < n; ++i)
      {
        Vec3 r;
        for (unsigned int d = 0; d < 3; ++d)
          r[d] = x[3 * i + d] - centroid[d];
        const Vec3 rot = dealii::cross_product_3d(w, r);
        for (unsigned int d = 0; d < 3; ++d)
          v[3 * i + d] -= mean_v[d] + rot[d];
      }
  }

  std::vector<Vec3>
  align_rigidly(const std::vector<Vec3> &from, const std::vector<Vec3> &to)
  {
    const std::size_t n = from.size();
    Vec3              cf, ct;
    for (std::size_t i = 0; i < n; ++i)
      cf += from[i] / double(n), ct += to[i] / double(n);
    // Kabsch: H = sum (f - cf)(t - ct)^T = U S V^T, R = V diag(1, 1, det) U^T.
    dealii::LAPACKFullMatrix<double> h(3, 3);
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          h(a, b) += (from[i][a] - cf[a]) * (to[i][b] - ct[b]);
    h.compute_svd();
    const auto &u = h.get_svd_u(), &vt = h.get_svd_vt();
    dealii::Tensor<2, 3> U, V;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
        U[a][b] = u(a, b), V[a][b] = vt(b, a);
    const double         det = dealii::determinant(V * dealii::transpose(U));
    dealii::Tensor<2, 3> D;
    D[0][0] = 1., D[1][1] = 1., D[2][2] = det < 0 ? -1. : 1.;
    const dealii::Tensor<2, 3> R = V * D * dealii::transpose(U);
    std::vector<Vec3>          out(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = R * (from[i] - cf) + ct;
    return out;
  }
} // namespace topofem::spring_lattice
