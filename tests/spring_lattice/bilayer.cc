// verification.md §D, bilayer: a strip whose top layer is stretched by l_t and
// bottom layer by l_b along its length (thickness t) bends into a cylinder of
// mid-surface radius R = (t/2)(l_t + l_b)/(l_t - l_b) (to 2%).
#include "model_driver.h"
#include "test_tools.h"

using namespace lattice_test;

int
main()
{
  const double l_t = 1.1, l_b = 1.0, t = 0.1;
  const auto   r = relax(R"(
      subsection Lattice
        set Shape = rectangle
        set Spacing = 0.04
        set Thickness = 0.1
        subsection Rectangle
          set Length = 2
          set Width = 0.4
        end
      end
      subsection Spontaneous deformation
        set Director = expression
        set Director field = 1; 0; 0
        subsection Principal stretches
          set lp = layer == 1 ? 1.1 : 1.0
          set ln = 1
        end
      end
      subsection Initial shape
        set Normal displacement = 0.2 * (1 - x^2)
      end
      subsection Relaxer
        set Force tolerance = 1e-9
        set Maximum iterations = 50000
      end)", "bilayer strip");
  check("converged", r.result.converged);
  const auto mid = mid_surface(r.lattice, r.x);
  // Cylinder axis: the relaxed direction of the reference y axis (along which
  // nothing bends): sum over nodes of y_ref * x, normalised.
  Vec3 axis, centroid;
  for (unsigned int i = 0; i < r.lattice.n_surface; ++i)
    axis += r.deformation.coordinates[i].y * mid[i], centroid += mid[i] / double(mid.size());
  axis /= axis.norm();
  // Circle fit in the plane normal to the axis: |q|^2 = 2 c.q + d in 2D.
  Vec3 e1 = mid[0] - centroid;
  e1 -= (e1 * axis) * axis;
  e1 /= e1.norm();
  const Vec3           e2 = dealii::cross_product_3d(axis, e1);
  dealii::Tensor<2, 3> A;
  dealii::Tensor<1, 3> b;
  for (const Vec3 &p : mid)
    {
      const double u = (p - centroid) * e1, v = (p - centroid) * e2, row[3] = {2 * u, 2 * v, 1.};
      for (unsigned int i = 0; i < 3; ++i)
        {
          for (unsigned int j = 0; j < 3; ++j)
            A[i][j] += row[i] * row[j];
          b[i] += row[i] * (u * u + v * v);
        }
    }
  const auto   s = dealii::invert(A) * b;
  const double R = std::sqrt(s[2] + s[0] * s[0] + s[1] * s[1]);
  const double expected = 0.5 * t * (l_t + l_b) / (l_t - l_b);
  check_close("mid-surface radius / ((t/2)(l_t+l_b)/(l_t-l_b))", R / expected, 1., 0.02);
  // The radius from the mean curvature operator, H = 1/(2R), in the interior.
  const auto c        = compute_curvatures(mid, r.lattice.triangles);
  const auto interior = interior_vertices(r.lattice.triangles, mid.size(), 2);
  double     h = 0., a = 0.;
  for (unsigned int i = 0; i < mid.size(); ++i)
    if (interior[i])
      h += std::abs(c.mean[i]) * c.area[i], a += c.area[i];
  check_close("interior |H| * 2 R_theory", 2. * expected * h / a, 1., 0.05);
  return result();
}
