#pragma once
// Shared by the TopoSPAM-dome tests: the reference data and the dome height.
#include <topofem/spring_lattice/energy.h>
#include <topofem/spring_lattice/lattice_source.h>

#include <cmath>
#include <filesystem>

namespace lattice_test
{
  using namespace topofem::spring_lattice;

  inline std::filesystem::path
  dome_directory()
  {
    return std::filesystem::path(TOPOFEM_SOURCE_DIR) /
           "../shared/reference/topospam/spring_lattice_dome";
  }

  // Rim-to-apex height of a mid-surface: from the node nearest the axis of the
  // reference disk to the centroid of the rim nodes (reference r > 0.95 r_max).
  inline double
  dome_height(const Lattice &lattice, const std::vector<Vec3> &positions)
  {
    const auto mid = mid_surface(lattice, positions);
    double     rmax = 0., rmin = 1e300;
    for (unsigned int i = 0; i < lattice.n_surface; ++i)
      rmax = std::max(rmax, std::hypot(lattice.reference[i][0], lattice.reference[i][1]));
    Vec3         rim, apex;
    unsigned int n_rim = 0;
    for (unsigned int i = 0; i < lattice.n_surface; ++i)
      {
        const double r = std::hypot(lattice.reference[i][0], lattice.reference[i][1]);
        if (r > 0.95 * rmax)
          rim += mid[i], ++n_rim;
        if (r < rmin)
          rmin = r, apex = mid[i];
      }
    return (apex - rim / double(n_rim)).norm();
  }

  // Largest node distance between a and b after the rigid motion that best maps a onto b.
  inline double
  distance_after_alignment(const std::vector<Vec3> &a, const std::vector<Vec3> &b)
  {
    const auto aligned = align_rigidly(a, b);
    double     d       = 0.;
    for (std::size_t i = 0; i < b.size(); ++i)
      d = std::max(d, (aligned[i] - b[i]).norm());
    return d;
  }
} // namespace lattice_test
