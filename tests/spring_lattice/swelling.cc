// verification.md §D, curvature from the metric: conformal swelling s(r)
// (lp = ln = s, lt = 1) prescribes the metric s^2 (dr^2 + r^2 dtheta^2) of
// Gaussian curvature K = -Laplace(ln s) / s^2.
//   s = s0 / (1 + r^2/r0^2): a sphere of radius s0 r0 / 2 (K = 4/(s0 r0)^2);
//   s = s0 / (1 - r^2/r0^2): K = -4/(s0 r0)^2 (hyperbolic).
// Checked: the sphere radius (least-squares fit) within 2%, the interior
// Gaussian curvature (area-weighted mean of the angle deficit) within 10%.
#include "model_driver.h"
#include "test_tools.h"

using namespace lattice_test;

namespace
{
  Relaxed
  swell(const std::string &swelling, const double radius, const std::string &label)
  {
    return relax(R"(
      subsection Lattice
        set Shape = disk
        set Spacing = 0.04
        set Thickness = 0.02
        subsection Disk
          set Radius = )" + std::to_string(radius) + R"(
        end
      end
      subsection Spontaneous deformation
        set Pattern = swelling
        set Function constants = s0=2, r0=1
        subsection Swelling
          set Swelling factor = )" + swelling + R"(
        end
      end
      subsection Initial shape
        set Normal displacement = 0.2 * (1 - r^2)
      end
      subsection Relaxer
        set Force tolerance = 1e-8
        set Maximum iterations = 20000
      end)", label);
  }

  // Area-weighted mean Gaussian curvature over mid-surface nodes with reference r < r_in.
  double
  interior_curvature(const Relaxed &r, const double r_in)
  {
    const auto mid = mid_surface(r.lattice, r.x);
    const auto c   = compute_curvatures(mid, r.lattice.triangles);
    double     ka = 0., a = 0.;
    for (unsigned int i = 0; i < r.lattice.n_surface; ++i)
      if (r.deformation.coordinates[i].r < r_in)
        ka += c.gaussian[i] * c.area[i], a += c.area[i];
    return ka / a;
  }
} // namespace

int
main()
{
  const double s0 = 2., r0 = 1.;
  {
    const Relaxed r = swell("s0 / (1 + r^2 / r0^2)", 0.8, "sphere swelling");
    check("converged", r.result.converged);
    const auto        mid = mid_surface(r.lattice, r.x);
    std::vector<Vec3> inner;
    for (unsigned int i = 0; i < r.lattice.n_surface; ++i)
      if (r.deformation.coordinates[i].r < 0.7)
        inner.push_back(mid[i]);
    const double R = fit_sphere(inner).second;
    check_close("sphere radius / (s0 r0 / 2)", R / (s0 * r0 / 2.), 1., 0.02);
    check_close("interior K / (4 / (s0 r0)^2)", interior_curvature(r, 0.5) / (4. / (s0 * r0 * s0 * r0)), 1., 0.1);
  }
  {
    const Relaxed r = swell("s0 / (1 - r^2 / r0^2)", 0.6, "hyperbolic swelling");
    check("converged", r.result.converged);
    check_close("interior K / (-4 / (s0 r0)^2)", interior_curvature(r, 0.4) / (-4. / (s0 * r0 * s0 * r0)), 1., 0.1);
  }
  return result();
}
