// verification.md §D / issue 5: the discrete curvature operators on sampled
// surfaces: sphere of radius R (K = 1/R^2, H = 1/R; Gauss-Bonnet: the angle
// deficits of a closed genus-0 mesh sum to 4 pi exactly) and cylinder of
// radius R (K = 0, H = 1/(2R)).
#include <topofem/spring_lattice/curvature.h>
#include <topofem/spring_lattice/lattice_source.h>

#include "test_tools.h"

using namespace topofem::spring_lattice;
using namespace lattice_test;

int
main()
{
  {
    const double      R = 2.;
    const unsigned    n = 4000;
    std::vector<Vec3> p;
    const double      golden = M_PI * (3. - std::sqrt(5.));
    for (unsigned k = 0; k < n; ++k)
      {
        const double z = 1. - (2. * k + 1.) / n, rho = std::sqrt(1. - z * z);
        p.push_back(R * Vec3{{rho * std::cos(golden * k), rho * std::sin(golden * k), z}});
      }
    const auto t = convex_hull_triangles(p);
    const auto c = compute_curvatures(p, t);
    double     total = 0., k_err = 0., h_err = 0., k_rms = 0., h_rms = 0.;
    for (unsigned i = 0; i < n; ++i)
      {
        total += c.gaussian[i] * c.area[i];
        k_err = std::max(k_err, std::abs(c.gaussian[i] * R * R - 1.));
        h_err = std::max(h_err, std::abs(c.mean[i] * R - 1.));
        k_rms += std::pow(c.gaussian[i] * R * R - 1., 2) / n;
        h_rms += std::pow(c.mean[i] * R - 1., 2) / n;
      }
    check_close("sphere: sum of angle deficits / 4 pi", total / (4. * M_PI), 1., 1e-12);
    // Pointwise, the operators are exact up to O(h^2) on regular neighbourhoods
    // but only O(1)-consistent on irregular ones (Fibonacci poles, seams):
    // RMS within 1%, every vertex within 5% at 4000 points.
    check_below("sphere: RMS of K R^2 - 1", std::sqrt(k_rms), 0.01);
    check_below("sphere: RMS of H R - 1", std::sqrt(h_rms), 0.01);
    check_below("sphere: max |K R^2 - 1| over all vertices", k_err, 0.05);
    check_below("sphere: max |H R - 1| over all vertices", h_err, 0.05);
  }
  {
    // Cylinder of radius R, axis z: rings of m nodes, every other ring rotated
    // by half a step (a triangular lattice rolled up), triangles by hand.
    const double      R = 1.5;
    const unsigned    m = 80, rings = 40;
    const double      dphi = 2. * M_PI / m, dz = R * dphi * std::sqrt(3.) / 2.;
    std::vector<Vec3> p;
    for (unsigned j = 0; j < rings; ++j)
      for (unsigned i = 0; i < m; ++i)
        {
          const double phi = (i + 0.5 * (j % 2)) * dphi;
          p.push_back(Vec3{{R * std::cos(phi), R * std::sin(phi), j * dz}});
        }
    std::vector<std::array<unsigned, 3>> t;
    for (unsigned j = 0; j + 1 < rings; ++j)
      for (unsigned i = 0; i < m; ++i)
        {
          const unsigned a = j * m + i, b = j * m + (i + 1) % m, c = (j + 1) * m + i, d = (j + 1) * m + (i + 1) % m;
          if (j % 2 == 0)
            t.push_back({{a, b, c}}), t.push_back({{b, d, c}});
          else
            t.push_back({{a, b, d}}), t.push_back({{a, d, c}});
        }
    const auto c        = compute_curvatures(p, t);
    const auto interior = interior_vertices(t, p.size(), 1);
    double     k_max = 0., h_err = 0.;
    for (unsigned i = 0; i < p.size(); ++i)
      if (interior[i])
        {
          k_max = std::max(k_max, std::abs(c.gaussian[i]) * R * R);
          h_err = std::max(h_err, std::abs(c.mean[i] * 2. * R - 1.));
        }
    check_below("cylinder: max |K| R^2 over interior vertices", k_max, 1e-10);
    check_below("cylinder: max |2 H R - 1| over interior vertices", h_err, 0.01);
  }
  return result();
}
