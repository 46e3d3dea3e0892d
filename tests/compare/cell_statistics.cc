// Cell statistics on a frame whose numbers are known exactly: the cube inscribed in
// the sphere of radius R (8 junctions, 6 square cells, 12 bonds), listed with mixed
// orientations and shifted off the origin. Each face: side s = 2R/sqrt(3), fan and
// polygon area s^2, perimeter 4s, shape index 4, 4 neighbours (6 - 12/Nc = 4, Euler);
// spherical area 4 pi R^2 / 6 (the six faces tile the sphere); radius R; the fitted
// sphere's centre is the shift; W = 6 K/2 (s^2 - A0)^2 + 12 Lambda s. The polarity e_phi
// about z on the four side faces and z on the top and bottom: polarity order over the 12
// bonds (8 side-top/bottom bonds with p_a . p_b = 0, 4 side-side bonds with 0), rotational
// order |sum n x p| / 6 = 4/6. Distributions: a sample against its permutation is zero; a
// sample against itself shifted by c differs by c (max and quantile L2).

#include <topofem/compare/cell_statistics.h>

#include "check.h"

#include <algorithm>
#include <cmath>
#include <random>

using namespace topofem::compare;
using namespace compare_test;

int
main()
{
  const double           R = 2.5, s = 2 * R / std::sqrt(3.0);
  const dealii::Point<3> shift(0.3, -1.1, 0.7);
  ParticleData           cube;
  cube.source = "cube";
  for (int i = 0; i < 8; ++i)
    cube.points.push_back(shift + dealii::Point<3>(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1) * (R / std::sqrt(3.0)));
  // Faces -x, +x, -y, +y, -z, +z, some clockwise, some counter-clockwise seen from outside.
  cube.polygons = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  PointField p{3, {0, -1, 0, 0, 1, 0, 1, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 1}}; // e_phi on the sides; z
  cube.cell_fields["polarity"] = p;

  CellStatisticsOptions options;
  options.bond_tension   = 0.3;
  options.preferred_area = 2;
  for (const CellAreaMeasure area : {CellAreaMeasure::fan, CellAreaMeasure::polygon, CellAreaMeasure::spherical})
    {
      options.area        = area;
      options.energy_area = area;
      const CellFrameStatistics c = cell_statistics(cube, options);
      const double a = area == CellAreaMeasure::spherical ? 4 * M_PI * R * R / 6 : s * s;
      double       max_area = 0, max_perimeter = 0, max_q = 0;
      for (unsigned int k = 0; k < 6; ++k)
        {
          max_area      = std::max(max_area, std::abs(c.area[k] - a));
          max_perimeter = std::max(max_perimeter, std::abs(c.perimeter[k] - 4 * s));
          max_q         = std::max(max_q, std::abs(c.shape_index[k] - 4 * s / std::sqrt(a)));
        }
      const std::string name = area == CellAreaMeasure::fan ? "fan" : area == CellAreaMeasure::polygon ? "polygon" : "spherical";
      check_close(max_area, 0, 1e-12, name + ": every cell's area is " + std::to_string(a));
      check_close(max_perimeter, 0, 1e-12, name + ": perimeter 4s");
      check_close(max_q, 0, 1e-12, name + ": shape index P / sqrt(A)");
      check_close(c.energy, 3 * std::pow(a - 2, 2) + 12 * 0.3 * s, 1e-12, name + ": W = 6 K/2 (A - A0)^2 + 12 Lambda s");
    }
  const CellFrameStatistics c = cell_statistics(cube, options);
  check(std::all_of(c.neighbours.begin(), c.neighbours.end(), [](double n) { return n == 4; }),
        "every face has 4 neighbours (6 - 12/Nc = 4)");
  check_close(c.sphere_centre.distance(shift), 0, 1e-12, "fitted sphere centre = the shift");
  check_close(c.radius, R, 1e-12, "radius R");
  check_close(c.radius_std, 0, 1e-7, "radius spread 0");
  check(c.n_bonds == 12, "12 bonds");
  check_close(*c.polarity_order, 0, 1e-12, "polarity order: neighbouring faces' p are orthogonal");
  check_close(*c.rotational_order, 4.0 / 6, 1e-12, "rotational order |sum n x p| / Nc = 4/6");

  ParticleData flat = cube;
  flat.polygons.clear();
  check_throws([&] { cell_statistics(flat, options); }, {"cube", "no cells"}, "a frame without cells is refused");

  std::mt19937                     random(5);
  std::uniform_real_distribution<> u(0, 1);
  std::vector<double>              x(300);
  for (double &v : x)
    v = 1 + u(random);
  std::vector<double> shuffled = x, shifted = x;
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  for (double &v : shifted)
    v += 0.05;
  const DistributionDifference same = compare_distributions(shuffled, x);
  check(same.relative_l2 == 0 && same.max_abs == 0, "a sample against its permutation: zero");
  const DistributionDifference d = compare_distributions(shifted, x);
  double rms = 0;
  for (const double v : x)
    rms += v * v / x.size();
  check_close(d.max_abs, 0.05, 1e-12, "a sample shifted by 0.05: max quantile difference 0.05");
  check_close(d.relative_l2, 0.05 / std::sqrt(rms), 1e-12, "... relative L2 0.05 / rms");
  check_close(d.mean_a - d.mean_b, 0.05, 1e-12, "... means 0.05 apart");
  std::vector<double> doubled = x;
  doubled.insert(doubled.end(), x.begin(), x.end());
  check(compare_distributions(doubled, x).relative_l2 == 0, "each value twice: the same distribution (sizes differ)");

  std::cout << (failures == 0 ? "all passed" : std::to_string(failures) + " failed") << std::endl;
  return failures == 0 ? 0 : 1;
}
