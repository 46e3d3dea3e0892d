// Benchmark (label "benchmark"), verification.md §C rigidity transition: a
// relaxed disordered tissue has mean shape index ~3.81 for p0 below 3.81 and
// ~p0 above. p0 scan on random spherical Voronoi tissues of Nc cells
// (tests/vertex_model/rigidity_relaxation.h: polygon area, L-BFGS, T1 and T2
// on), several seeds. Per p0: mean shape index q, mean P/P0 - 1, the excess
// energy e / (Gamma P0^2) (zero exactly in the floppy ground state), T1s, and
// the sphere's area deficit delta = 1 - mean A/A0 (times Nc). The onset is
// the smallest p0 with e / (Gamma P0^2) < 1e-5.
// Curvature: the cells are flat polygons inscribed in the sphere of area
// Nc A0, so mean A = A0 (1 - delta), delta ~ c/Nc (c = pi/sqrt 3 = 1.81 for
// regular hexagons). With the total area fixed, K/2 sum (A_a - A0)^2 =
// K/2 sum (A_a - mean A)^2 + const: the tissue behaves as a flat one of
// preferred area mean A, i.e. of target shape index p0 / sqrt(1 - delta).
// Hence above the transition q = p0 mean(A^-1/2) ~ p0 (1 + delta/2), and the
// onset is at p0* sqrt(1 - delta) for a flat p0*.
// Coarse checks: |q - 3.81| < 0.06 for p0 <= 3.7; |q - p0 mean(A^-1/2)| < 0.01
// for p0 >= 3.95. Then, for the first cell count and seed 1, the T1 energy
// barriers of Bi et al. (2015) (rigidity_relaxation.h: 12 bonds shrunk
// quasi-statically, the rest relaxed): mean and largest, in units of K A0^2.
// Arguments: seeds (default 2), then the cell counts (default 400 1600).

#include "../../tests/vertex_model/check.h"
#include "../../tests/vertex_model/rigidity_relaxation.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <vector>

using namespace vm_test;

int
main(int argc, char **argv)
{
  const unsigned int        seeds = argc > 1 ? std::atoi(argv[1]) : 2;
  std::vector<unsigned int> sizes;
  for (int i = 2; i < argc; ++i)
    sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty())
    sizes = {400, 1600};
  std::cout << std::setprecision(4)
            << "| Nc | p0 | q | mean P/P0 - 1 | e/(Gamma P0^2) | T1 | iterations | delta Nc | p0 mean(A^-1/2) |\n"
               "|---|---|---|---|---|---|---|---|---|\n";
  for (const unsigned int Nc : sizes)
    {
      double onset = 0;
      for (const double p0 : {3.5, 3.7, 3.8, 3.85, 3.88, 3.9, 3.92, 3.95, 4.0, 4.1})
        {
          RelaxedTissue mean;
          for (unsigned int seed = 1; seed <= seeds; ++seed)
            {
              const RelaxedTissue r = relax_random_tissue(Nc, p0, seed, 3000);
              mean.shape_index += r.shape_index / seeds;
              mean.fluid_shape_index += r.fluid_shape_index / seeds;
              mean.mean_perimeter += r.mean_perimeter / seeds;
              mean.mean_area += r.mean_area / seeds;
              mean.excess += r.excess / seeds;
              mean.t1 += r.t1;
              mean.iterations += r.iterations;
            }
          const double relative_excess = mean.excess / (0.5 * p0 * p0);
          if (onset == 0 && relative_excess < 1e-5)
            onset = p0;
          std::cout << "| " << Nc << " | " << p0 << " | " << mean.shape_index << " | " << mean.mean_perimeter / p0 - 1
                    << " | " << relative_excess << " | " << mean.t1 / seeds << " | " << mean.iterations / seeds << " | "
                    << (1 - mean.mean_area) * Nc << " | " << mean.fluid_shape_index << " |" << std::endl;
          if (p0 <= 3.7)
            check_close("Nc = " + std::to_string(Nc) + ", p0 = " + std::to_string(p0) + ": q near 3.81",
                        mean.shape_index, 3.81, 0.06);
          if (p0 >= 3.95)
            check_close("Nc = " + std::to_string(Nc) + ", p0 = " + std::to_string(p0) + ": q = p0 mean(A^-1/2)",
                        mean.shape_index, mean.fluid_shape_index, 0.01);
        }
      std::cout << "Nc = " << Nc << ": floppy (e/(Gamma P0^2) < 1e-5) from p0 = " << onset << " on\n";
    }
  std::cout << "\nT1 energy barriers, Nc = " << sizes[0] << ", seed 1, 12 bonds (units K A0^2)\n\n"
            << "| p0 | mean barrier | largest | smallest |\n|---|---|---|---|\n";
  for (const double p0 : {3.5, 3.7, 3.8, 3.85, 3.9, 3.95, 4.0})
    {
      Tissue tissue;
      relax_random_tissue(sizes[0], p0, 1, 3000, &tissue);
      const std::vector<double> b = t1_barriers(tissue, p0, 12);
      double mean = 0;
      for (const double x : b)
        mean += x / b.size();
      std::cout << "| " << p0 << " | " << mean << " | " << *std::max_element(b.begin(), b.end()) << " | "
                << *std::min_element(b.begin(), b.end()) << " |" << std::endl;
    }
  return result();
}
