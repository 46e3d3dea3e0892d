// Benchmark (label "benchmark"), verification.md §C rigidity transition: a
// relaxed disordered tissue has mean shape index ~3.81 for p0 below 3.81 and
// ~p0 above. p0 scan on random spherical Voronoi tissues of Nc cells
// (tests/vertex_model/rigidity_relaxation.h: polygon area, L-BFGS, T1 and T2
// on), several seeds. Per p0: mean shape index q, mean P/P0 - 1, the excess
// energy e / (Gamma P0^2) (zero exactly in the floppy ground state), T1s,
// relaxations that converged, and the sphere's area deficit delta =
// 1 - mean A/A0 (times Nc).
// Onset, per seed: the p0 where e / (Gamma P0^2) falls below 1e-5 for good
// (log e interpolated linearly between the grid points of the last
// crossing); reported as mean +- standard error over the seeds, with their
// range. A second, cruder criterion: the smallest grid p0 from which every
// relaxation runs to its budget (T1s never stop; below, L-BFGS converges or
// stops at round-off).
// Preparation: '--points repulsion' starts from Voronoi tissues of points
// relaxed by repulsion (nearly hexagonal) instead of uniformly random ones.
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
// Arguments: [SEEDS (default 2)] [Nc... (default 400 1600)] [--iterations N
// (L-BFGS budget per relaxation, default 3000)] [--points random|repulsion]
// [--no-barriers] [--perimeter-stiffness GAMMA (default 0.5; Bi et al.'s r)]
// [--t1-cutoff L (default 0.02; opening length 1.25 L)] [--p0 P,P,... (the p0 grid, ascending)].

#include "../../tests/vertex_model/check.h"
#include "../../tests/vertex_model/rigidity_relaxation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <vector>

using namespace vm_test;

namespace
{
  // The p0 where e (relative) falls below `threshold` for the last time on the grid.
  double
  floppy_onset(const std::vector<double> &p0, const std::vector<double> &e, const double threshold)
  {
    for (std::size_t i = p0.size(); i-- > 0;)
      if (e[i] >= threshold)
        {
          if (i + 1 == p0.size())
            return NAN;
          const double s = (std::log(threshold) - std::log(e[i])) / (std::log(e[i + 1]) - std::log(e[i]));
          return p0[i] + s * (p0[i + 1] - p0[i]);
        }
    return p0.front();
  }

  void
  print_spread(const std::string &what, const std::vector<double> &x)
  {
    double mean = 0, var = 0;
    for (const double v : x)
      mean += v / x.size();
    for (const double v : x)
      var += (v - mean) * (v - mean) / std::max<std::size_t>(1, x.size() - 1);
    std::cout << what << ": " << mean << " +- " << std::sqrt(var / x.size()) << " (standard error, " << x.size()
              << " seeds; range " << *std::min_element(x.begin(), x.end()) << " to "
              << *std::max_element(x.begin(), x.end()) << ")\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  unsigned int              seeds = 0, iterations = 3000;
  bool                      barriers = true;
  PointDistribution         points   = PointDistribution::random;
  RigidityProtocol          protocol;
  std::vector<unsigned int> sizes;
  std::vector<double>       grid = {3.5, 3.7, 3.8, 3.82, 3.84, 3.86, 3.88, 3.9, 3.92, 3.95, 4.0, 4.1};
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-barriers") == 0)
      barriers = false;
    else if (std::strcmp(argv[i], "--iterations") == 0 && i + 1 < argc)
      iterations = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--perimeter-stiffness") == 0 && i + 1 < argc)
      protocol.perimeter_stiffness = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--p0") == 0 && i + 1 < argc)
      {
        grid.clear();
        for (char *value = std::strtok(argv[++i], ","); value; value = std::strtok(nullptr, ","))
          grid.push_back(std::atof(value));
      }
    else if (std::strcmp(argv[i], "--t1-cutoff") == 0 && i + 1 < argc)
      protocol.t1_cutoff = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--points") == 0 && i + 1 < argc)
      points = std::strcmp(argv[++i], "repulsion") == 0 ? PointDistribution::repulsion : PointDistribution::random;
    else if (seeds == 0)
      seeds = std::atoi(argv[i]);
    else
      sizes.push_back(std::atoi(argv[i]));
  if (seeds == 0)
    seeds = 2;
  if (sizes.empty())
    sizes = {400, 1600};
  std::cout << std::setprecision(4) << seeds << " seeds, at most " << iterations << " L-BFGS iterations, "
            << (points == PointDistribution::random ? "uniformly random" : "repulsion-relaxed") << " points, Gamma = "
            << protocol.perimeter_stiffness << " (K = A0 = 1), T1 cutoff " << protocol.t1_cutoff << "\n\n"
            << "| Nc | p0 | q | mean P/P0 - 1 | e/(Gamma P0^2) | T1 | iterations | before the budget | delta Nc | p0 mean(A^-1/2) |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  const auto solid_points = std::count_if(grid.begin(), grid.end(), [](double x) { return x <= 3.7; });
  for (const unsigned int Nc : sizes)
    {
      std::vector<std::vector<double>> excess(seeds); // per seed, per p0
      std::vector<double>              plateau(seeds, 0.0);
      double                           stuck = 0;     // smallest p0 from which every relaxation runs to its budget
      for (const double p0 : grid)
        {
          RelaxedTissue mean;
          unsigned int  converged = 0;
          for (unsigned int seed = 1; seed <= seeds; ++seed)
            {
              const RelaxedTissue r = relax_random_tissue(Nc, p0, seed, iterations, nullptr, points, protocol);
              mean.shape_index += r.shape_index / seeds;
              mean.fluid_shape_index += r.fluid_shape_index / seeds;
              mean.mean_perimeter += r.mean_perimeter / seeds;
              mean.mean_area += r.mean_area / seeds;
              mean.excess += r.excess / seeds;
              mean.t1 += r.t1;
              mean.iterations += r.iterations;
              converged += r.stop != RelaxationStop::iterations;
              excess[seed - 1].push_back(r.excess / (protocol.perimeter_stiffness * p0 * p0));
              if (p0 <= 3.7)
                plateau[seed - 1] += r.shape_index / solid_points;
            }
          if (converged > 0)
            stuck = 0;
          else if (stuck == 0)
            stuck = p0;
          const double relative_excess = mean.excess / (protocol.perimeter_stiffness * p0 * p0);
          std::cout << "| " << Nc << " | " << p0 << " | " << mean.shape_index << " | " << mean.mean_perimeter / p0 - 1
                    << " | " << relative_excess << " | " << mean.t1 / seeds << " | " << mean.iterations / seeds << " | "
                    << converged << "/" << seeds << " | " << (1 - mean.mean_area) * Nc << " | "
                    << mean.fluid_shape_index << " |" << std::endl;
          if (p0 <= 3.7)
            check_close("Nc = " + std::to_string(Nc) + ", p0 = " + std::to_string(p0) + ": q near 3.81",
                        mean.shape_index, 3.81, 0.06);
          if (p0 >= 3.95)
            check_close("Nc = " + std::to_string(Nc) + ", p0 = " + std::to_string(p0) + ": q = p0 mean(A^-1/2)",
                        mean.shape_index, mean.fluid_shape_index, 0.01);
        }
      std::vector<double> onsets;
      for (unsigned int s = 0; s < seeds; ++s)
        {
          onsets.push_back(floppy_onset(grid, excess[s], 1e-5));
          std::cout << "Nc = " << Nc << ", seed " << s + 1 << ": e/(Gamma P0^2) < 1e-5 from p0 = " << onsets.back()
                    << ", solid q (mean over p0 <= 3.7) = " << plateau[s] << '\n';
        }
      print_spread("Nc = " + std::to_string(Nc) + ": onset (e/(Gamma P0^2) < 1e-5)", onsets);
      print_spread("Nc = " + std::to_string(Nc) + ": solid q", plateau);
      std::cout << "Nc = " << Nc << ": every relaxation runs to its " << iterations << " iterations "
                << (stuck > 0 ? "from p0 = " + std::to_string(stuck) + " on" : "at no p0 up to the largest") << "\n\n";
    }
  if (!barriers)
    return result();
  std::cout << "\nT1 energy barriers, Nc = " << sizes[0] << ", seed 1, 12 bonds (units K A0^2)\n\n"
            << "| p0 | mean barrier | largest | smallest |\n|---|---|---|---|\n";
  for (const double p0 : {3.5, 3.7, 3.8, 3.85, 3.9, 3.95, 4.0})
    {
      Tissue tissue;
      relax_random_tissue(sizes[0], p0, 1, iterations, &tissue, points, protocol);
      const std::vector<double> b = t1_barriers(tissue, p0, 12, protocol);
      double mean = 0;
      for (const double x : b)
        mean += x / b.size();
      std::cout << "| " << p0 << " | " << mean << " | " << *std::max_element(b.begin(), b.end()) << " | "
                << *std::min_element(b.begin(), b.end()) << " |" << std::endl;
    }
  return result();
}
