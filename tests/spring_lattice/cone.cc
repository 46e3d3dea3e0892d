// verification.md §D, cone: a radial director with constant lp = l_r and
// ln = l_theta < l_r turns a disk into a cone of half-angle
// sin(alpha) = l_theta / l_r, base radius l_theta r_max and tip deficit
// 2 pi (1 - l_theta / l_r). Checked to 2 degrees (angle) on two resolutions,
// refining spacing and thickness together: the thick sheet's bending rounds the
// tip and widens the cone by O(thickness / r_max) (about 1 degree at t = 0.05,
// 0.5 degree at t = 0.025). The initial shape is a cone guess, so that the
// thin sheet does not get caught in a wrinkled local minimum on its way from flat.
#include "model_driver.h"
#include "test_tools.h"

using namespace lattice_test;

namespace
{
  void
  check_cone(const double spacing, const double thickness)
  {
    const double l_r = 1.25, l_theta = 1.0, r_max = 1.;
    const auto   r   = relax(R"(
      subsection Lattice
        set Shape = disk
        set Spacing = )" + std::to_string(spacing) + R"(
        set Thickness = )" + std::to_string(thickness) + R"(
      end
      subsection Spontaneous deformation
        set Director = radial
        subsection Principal stretches
          set lp = 1.25
          set ln = 1
        end
      end
      subsection Initial shape
        set Normal displacement = 0.3 * (1 - r)
      end
      subsection Relaxer
        set Force tolerance = 1e-8
      end)", "cone, spacing " + std::to_string(spacing));
    const std::string tag = " (h = " + std::to_string(spacing) + ")";
    check(tag + " converged", r.result.converged);

    const auto   mid = mid_surface(r.lattice, r.x);
    Vec3         apex, rim_centre;
    double       r_min = 1e300;
    unsigned int n_rim = 0;
    std::vector<Vec3> rim;
    for (unsigned int i = 0; i < r.lattice.n_surface; ++i)
      {
        const double rr = r.deformation.coordinates[i].r;
        if (rr < r_min)
          r_min = rr, apex = mid[i];
        if (rr > r_max - 1e-9)
          rim.push_back(mid[i]), rim_centre += mid[i], ++n_rim;
      }
    rim_centre /= double(n_rim);
    double base = 0., slant = 0.;
    for (const Vec3 &q : rim)
      base += (q - rim_centre).norm() / n_rim, slant += (q - apex).norm() / n_rim;
    const double alpha = std::asin(base / slant) * 180. / M_PI;
    check_close("half-angle alpha [deg]" + tag, alpha, std::asin(l_theta / l_r) * 180. / M_PI, 2.);
    check_close("base radius / (l_theta r_max)" + tag, base / (l_theta * r_max), 1., 0.02);

    // Gauss-Bonnet: the curvature integrated over the inner disk r < r_max/2
    // is the tip's deficit angle (the cone's flanks are flat).
    const auto curvature = compute_curvatures(mid, r.lattice.triangles);
    double     deficit   = 0.;
    for (unsigned int i = 0; i < r.lattice.n_surface; ++i)
      if (r.deformation.coordinates[i].r < 0.5 * r_max)
        deficit += curvature.gaussian[i] * curvature.area[i];
    const double expected = 2. * M_PI * (1. - l_theta / l_r);
    check_close("tip deficit / 2 pi (1 - l_theta/l_r)" + tag, deficit / expected, 1., 0.05);
  }
} // namespace

int
main()
{
  check_cone(0.1, 0.05);
  check_cone(0.05, 0.025);
  return result();
}
