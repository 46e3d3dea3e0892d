// verification.md §D: a uniform spontaneous deformation lambda (any SPD
// tensor) is compatible: the relaxed lattice is the affine image lambda X of
// the reference (up to a rigid motion) and the energy vanishes (< 1e-14).
#include <topofem/spring_lattice/energy.h>

#include "dome_common.h"
#include "model_driver.h"
#include "test_tools.h"

using namespace lattice_test;

namespace
{
  void
  check_affine(const Relaxed &r, const dealii::Tensor<2, 3> &lambda, const std::string &label)
  {
    std::vector<Vec3> target;
    for (const Vec3 &X : r.lattice.reference)
      target.push_back(lambda * X);
    check_below(label + ": energy", r.result.energy, 1e-14);
    check_below(label + ": max distance to lambda X after rigid alignment",
                distance_after_alignment(r.x, target), 1e-6);
  }
} // namespace

int
main()
{
  // Frame pattern with a constant oblique director: lambda = lp pp + ln nn + lt tt.
  const double   lp = 1.3, ln = 0.8, lt = 1.15;
  const double   c = std::cos(0.4), s = std::sin(0.4);
  const std::string common = R"(
    subsection Relaxer
      set Method = lbfgs
      set Force tolerance = 1e-10
      set Maximum iterations = 20000
    end
    subsection Initial shape
      set Normal displacement = 0.01 * (1 - r^2)
    end
    subsection Spontaneous deformation
      set Director = expression
      set Director field = )" + std::to_string(c) + "; " + std::to_string(s) + R"(; 0
      subsection Principal stretches
        set lp = 1.3
        set ln = 0.8
        set lt = 1.15
      end
    end
)";
  dealii::Tensor<2, 3> lambda;
  const Vec3           p{{c, s, 0.}}, n{{-s, c, 0.}}, t{{0., 0., 1.}};
  lambda = lp * dealii::outer_product(p, p) + ln * dealii::outer_product(n, n) + lt * dealii::outer_product(t, t);

  check_affine(relax(common + R"(
    subsection Lattice
      set Shape = disk
      set Spacing = 0.15
      set Thickness = 0.1
    end)", "two-layer disk, triangular lattice"), lambda, "two-layer disk");

  check_affine(relax(common + R"(
    subsection Lattice
      set Shape = rectangle
      set Node placement = poisson disk
      set Seed = 7
      set Spacing = 0.15
      set Thickness = 0.1
    end)", "two-layer square, Poisson-disk sampling"), lambda, "Poisson-disk square");

  // Closed sphere and spherical cap (frames vary from node to node, but an
  // isotropic lambda = 1.2 I is uniform whatever the frame).
  {
    dealii::Tensor<2, 3> iso;
    iso[0][0] = iso[1][1] = iso[2][2] = 1.2;
    const std::string stretch = R"(
      subsection Relaxer
        set Force tolerance = 1e-10
        set Maximum iterations = 20000
      end
      subsection Spontaneous deformation
        subsection Principal stretches
          set lp = 1.2
          set ln = 1.2
          set lt = 1.2
        end
      end
)";
    check_affine(relax(stretch + "subsection Lattice\nset Shape = sphere\nset Spacing = 0.25\nset Node placement = poisson disk\nend",
                       "two-layer sphere, Poisson-disk"), iso, "sphere");
    check_affine(relax(stretch + "subsection Lattice\nset Shape = spherical cap\nset Spacing = 0.1\nset Thickness = 0.05\nend",
                       "two-layer spherical cap"), iso, "spherical cap");
  }

  // A general SPD tensor (not aligned with the sheet's normal) applied directly.
  {
    Relaxed              r = relax(common + "subsection Lattice\n set Shape = annulus\n set Spacing = 0.15\n end",
                      "annulus (reference)");
    dealii::Tensor<2, 3> A;
    A[0][0] = 1.2, A[1][1] = 0.9, A[2][2] = 1.1, A[0][1] = A[1][0] = 0.15, A[0][2] = A[2][0] = 0.1,
    A[1][2] = A[2][1] = -0.05;
    set_rest_lengths(r.lattice, std::vector<dealii::Tensor<2, 3>>(r.lattice.n_nodes(), A));
    SpringEnergy        energy(r.lattice, true);
    std::vector<double> x = flatten(r.lattice.reference);
    dealii::ParameterHandler prm;
    RelaxerRegistry::declare_all_parameters(prm);
    auto relaxer = RelaxerRegistry::create("lbfgs");
    relaxer->parse_parameters(prm);
    StoppingRules rules;
    rules.force_tolerance = 1e-10;
    r.result = relaxer->minimize(energy, x, rules);
    r.x      = unflatten(x);
    check_affine(r, A, "annulus, general SPD tensor");
  }
  return result();
}
