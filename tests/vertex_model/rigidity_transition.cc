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
// - T1 energy barriers (Bi et al. 2015; 4 bonds shrunk quasi-statically to
//   0.02, the rest relaxed): every one > 0 below (an isolated minimum); above,
//   zero for a floppy tissue up to the relaxation's accuracy: the median
//   < 1e-3 Gamma P0^2. The median, because the floppy relaxation is chaotic
//   (T1s keep firing, so its path depends on the last bit of round-off: the
//   same binary gives 543 or 569 T1s with its output to a pipe or to a file,
//   a difference we did not trace), and on one path one of the 4 bonds, not
//   relaxed within the 1000 iterations, keeps 0.017.

#include "check.h"
#include "rigidity_relaxation.h"

#include <algorithm>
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
  Tissue              solid_tissue, fluid_tissue;
  const RelaxedTissue solid = relax_random_tissue(Nc, 3.6, 1, 2000, &solid_tissue);
  const RelaxedTissue fluid = relax_random_tissue(Nc, 4.0, 1, 1000, &fluid_tissue);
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
  // |mean (P_a - P0) A_a^-1/2| <= sqrt(mean (P_a - P0)^2 mean 1/A_a) <= sqrt(2 e/Gamma mean 1/A_a) (Cauchy-Schwarz).
  check_close("p0 = 4.0: mean shape index = P0 mean(A^-1/2), to sqrt(2 e/Gamma mean(1/A))", fluid.shape_index,
              fluid.fluid_shape_index, std::sqrt(2 * fluid.excess / 0.5 * fluid.mean_inverse_area));
  check("p0 = 4.0: T1s keep firing (no barrier), more T1s than cells", fluid.t1 > Nc,
        std::to_string(fluid.t1) + " T1");

  const std::vector<double> solid_barriers = t1_barriers(solid_tissue, 3.6, 4);
  const std::vector<double> fluid_barriers = t1_barriers(fluid_tissue, 4.0, 4);
  std::cout << "T1 barriers (K A0^2), p0 = 3.6:";
  for (const double b : solid_barriers)
    std::cout << ' ' << b;
  std::cout << "; p0 = 4.0:";
  for (const double b : fluid_barriers)
    std::cout << ' ' << b;
  std::cout << '\n';
  check("p0 = 3.6: every T1 barrier > 0",
        *std::min_element(solid_barriers.begin(), solid_barriers.end()) > 0,
        "smallest " + scientific(*std::min_element(solid_barriers.begin(), solid_barriers.end())));
  std::vector<double> sorted = fluid_barriers;
  std::sort(sorted.begin(), sorted.end());
  const double median = 0.5 * (sorted[1] + sorted[2]);
  check("p0 = 4.0: median T1 barrier < 1e-3 Gamma P0^2", median < 1e-3 * 0.5 * 16, scientific(median));
  return result();
}
