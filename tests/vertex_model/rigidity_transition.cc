// Rigidity transition of the shape index (verification.md §C), the cheap
// qualitative statement; the p0 scan near 3.81 is benchmarks/vertex_model/rigidity.cc.
// 200 random Voronoi cells on the sphere, relaxed (rigidity_relaxation.h):
// - p0 = 3.6, below the regular hexagon's 3.722: an n-gon has
//   P >= 2 sqrt(n tan(pi/n) A) (isoperimetric; also for a non-planar cell
//   and its vector area, since projecting on its plane shortens P), and this
//   bound, evaluated on the relaxed tissue, exceeds P0: the cells cannot
//   reach their preferred perimeter, the tissue is under tension
//   Gamma (P - P0) > 0, rigid, and the relaxation converges to an isolated
//   minimum; e >= Gamma/2 (mean P - P0)^2 > 0 (Jensen).
// - p0 = 4.0, well above 3.81: the ground state is floppy, every cell at
//   P = P0 and the mean area (e = 0 to the relaxation's accuracy), so the
//   mean shape index is P0 mean(A^-1/2) — p0 raised by the sphere's area
//   deficit (mean A < A0: the flat cells of a polyhedron inscribed in the
//   sphere of area Nc A0); bonds shrink at no cost, so T1s keep firing.

#include "check.h"
#include "rigidity_relaxation.h"

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

using namespace vm_test;

namespace
{
  std::string
  scientific(const double x)
  {
    std::ostringstream s;
    s << std::scientific << std::setprecision(2) << x;
    return s.str();
  }
} // namespace

int
main()
{
  const unsigned int  Nc    = 200;
  const RelaxedTissue solid = relax_random_tissue(Nc, 3.6, 1, 2000);
  const RelaxedTissue fluid = relax_random_tissue(Nc, 4.0, 1, 1000);
  for (const RelaxedTissue &r : {solid, fluid})
    std::cout << "p0 = " << r.p0 << ": " << r.iterations << " iterations, " << r.t1 << " T1, " << r.t2 << " T2, max |grad W| "
              << r.gradient << ", mean shape index " << r.shape_index << ", mean A " << r.mean_area << ", mean P/P0 "
              << r.mean_perimeter / r.p0 << ", excess e " << r.excess << '\n';
  auto relative_excess = [](const RelaxedTissue &r) { return r.excess / (0.5 * r.p0 * r.p0); }; // e / (Gamma P0^2)
  check("p0 = 3.6 (rigid): the relaxation converges", solid.gradient < 1e-6 || solid.stop == RelaxationStop::no_descent,
        "max |grad W| " + scientific(solid.gradient));
  check("p0 = 3.6: mean P >= mean 2 sqrt(n tan(pi/n) A) > P0 (tension)",
        solid.mean_perimeter >= solid.perimeter_bound && solid.perimeter_bound > solid.p0,
        std::to_string(solid.mean_perimeter) + " >= " + std::to_string(solid.perimeter_bound) + " > 3.6");
  const double tension_bound = 0.25 * (solid.mean_perimeter - solid.p0) * (solid.mean_perimeter - solid.p0);
  check("p0 = 3.6: e >= Gamma/2 (mean P - P0)^2 > 0", solid.excess >= tension_bound && tension_bound > 0,
        std::to_string(solid.excess) + " >= " + std::to_string(tension_bound));
  check("p0 = 4.0 (floppy): e / (Gamma P0^2) < 1e-6", relative_excess(fluid) < 1e-6,
        scientific(relative_excess(fluid)));
  check_relative("p0 = 4.0: mean shape index = P0 mean(A^-1/2)", fluid.shape_index, fluid.fluid_shape_index, 1e-4);
  check("p0 = 4.0: T1s keep firing (no barrier), more T1s than cells", fluid.t1 > Nc,
        std::to_string(fluid.t1) + " T1");
  return result();
}
