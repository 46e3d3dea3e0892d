#include <topofem/spring_lattice/curvature.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace topofem::spring_lattice
{
  namespace
  {
    std::vector<bool>
    boundary_vertices(const std::vector<std::array<unsigned int, 3>> &triangles, unsigned int n)
    {
      std::map<std::pair<unsigned int, unsigned int>, int> count;
      for (const auto &t : triangles)
        for (unsigned int e = 0; e < 3; ++e)
          ++count[{std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])}];
      std::vector<bool> b(n, false);
      for (const auto &[edge, c] : count)
        if (c == 1)
          b[edge.first] = b[edge.second] = true;
      return b;
    }
  } // namespace

  Curvatures
  compute_curvatures(const std::vector<Vec3> &x, const std::vector<std::array<unsigned int, 3>> &triangles)
  {
    const unsigned int n = x.size();
    Curvatures         c;
    c.area.assign(n, 0.);
    c.normal.assign(n, Vec3());
    c.boundary = boundary_vertices(triangles, n);
    std::vector<double> angle_sum(n, 0.);
    std::vector<Vec3>   laplacian(n); // sum (cot a + cot b)(x_i - x_j)
    for (const auto &t : triangles)
      {
        const Vec3   face = dealii::cross_product_3d(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
        const double area = 0.5 * face.norm();
        if (area == 0.)
          continue;
        std::array<double, 3> angle, cot;
        for (unsigned int k = 0; k < 3; ++k)
          {
            const Vec3 u = x[t[(k + 1) % 3]] - x[t[k]], v = x[t[(k + 2) % 3]] - x[t[k]];
            angle[k] = std::atan2(dealii::cross_product_3d(u, v).norm(), u * v);
            cot[k]   = (u * v) / dealii::cross_product_3d(u, v).norm();
          }
        const bool obtuse = *std::max_element(angle.begin(), angle.end()) > 0.5 * M_PI;
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
            angle_sum[i] += angle[k];
            c.normal[i] += face;
            // Edge (i, j) is opposite corner l, edge (i, l) opposite corner j.
            laplacian[i] += cot[(k + 2) % 3] * (x[i] - x[j]) + cot[(k + 1) % 3] * (x[i] - x[l]);
            if (!obtuse)
              c.area[i] += 0.125 * (cot[(k + 2) % 3] * (x[i] - x[j]).norm_square() +
                                    cot[(k + 1) % 3] * (x[i] - x[l]).norm_square());
            else
              c.area[i] += angle[k] > 0.5 * M_PI ? 0.5 * area : 0.25 * area;
          }
      }
    c.gaussian.assign(n, 0.);
    c.mean.assign(n, 0.);
    c.k1.assign(n, 0.);
    c.k2.assign(n, 0.);
    for (unsigned int i = 0; i < n; ++i)
      {
        if (c.area[i] == 0.)
          continue;
        c.normal[i] /= c.normal[i].norm();
        c.gaussian[i] = ((c.boundary[i] ? M_PI : 2. * M_PI) - angle_sum[i]) / c.area[i];
        // The mean-curvature normal: (1/2A) sum (cot a + cot b)(x_i - x_j) = 2 H n.
        c.mean[i]      = 0.25 * (laplacian[i] * c.normal[i]) / c.area[i];
        const double d = std::sqrt(std::max(c.mean[i] * c.mean[i] - c.gaussian[i], 0.));
        c.k1[i] = c.mean[i] + d, c.k2[i] = c.mean[i] - d;
      }
    return c;
  }

  std::vector<bool>
  interior_vertices(const std::vector<std::array<unsigned int, 3>> &triangles, const unsigned int n,
                    const unsigned int hops)
  {
    std::vector<bool> excluded = boundary_vertices(triangles, n);
    for (unsigned int h = 0; h < hops; ++h)
      {
        std::vector<bool> next = excluded;
        for (const auto &t : triangles)
          if (excluded[t[0]] || excluded[t[1]] || excluded[t[2]])
            next[t[0]] = next[t[1]] = next[t[2]] = true;
        excluded = next;
      }
    // Vertices of no triangle are not interior either.
    std::vector<bool> used(n, false);
    for (const auto &t : triangles)
      used[t[0]] = used[t[1]] = used[t[2]] = true;
    std::vector<bool> interior(n);
    for (unsigned int i = 0; i < n; ++i)
      interior[i] = used[i] && !excluded[i];
    return interior;
  }
} // namespace topofem::spring_lattice
