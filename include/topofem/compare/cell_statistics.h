#pragma once
// Statistics of a vertex-model frame (cells as polygons of junctions on a
// closed surface, e.g. a TopoSPAM organoid JSON frame or a TopoFEM tissue
// .vtp), computed the same way from any frame, so that two frames whose cell
// networks differ (TopoSPAM's noise is unseeded) can be compared by what both
// define: per-cell distributions (area, perimeter, shape index, neighbour
// count), the polarity and rotational order, the tissue radius and the work
// function W. Cells are oriented counter-clockwise about the outward direction
// first (TopoSPAM's files list them clockwise).
#include <topofem/compare/particle_data.h>

#include <deal.II/base/point.h>

#include <optional>
#include <string>
#include <vector>

namespace topofem::compare
{
  enum class CellAreaMeasure
  {
    fan,      // sum of the flat fan triangles about the junction mean (TopoFEM's default cell area)
    polygon,  // length of the vector area (TopoFEM's 'polygon' cell area)
    spherical // the geodesic polygon on the fitted sphere: the cells' areas sum to 4 pi R^2 exactly
  };

  struct CellStatisticsOptions
  {
    CellAreaMeasure area = CellAreaMeasure::fan;
    // The cell field of the polarity ("auto": cells_polarity or polarity, if the frame has one).
    std::string polarity_field = "auto";
    // W = sum_a [K/2 (A_a - A0)^2 + Gamma/2 P_a^2] + Lambda sum_bonds l, with A the energy_area measure.
    CellAreaMeasure energy_area         = CellAreaMeasure::fan;
    double          area_stiffness      = 1;
    double          preferred_area      = 1;
    double          bond_tension        = 0;
    double          perimeter_stiffness = 0;
  };

  struct CellFrameStatistics
  {
    std::vector<double>           area, perimeter, shape_index, neighbours; // per cell
    std::vector<dealii::Point<3>> cell_centres;                             // mean of each cell's junctions
    // The least-squares sphere through the junctions (|x|^2 = 2 c.x + k): its
    // centre, and the junctions' mean distance from it and that's spread.
    dealii::Point<3> sphere_centre;
    double           radius = 0, radius_std = 0;
    // Mean over bonds between two cells of p_a . p_b (p normalised), and
    // |sum_a n_a x p_a| / Nc (n_a: the direction of the cell centre from the
    // sphere centre): TopoFEM's 'polarity order' and 'rotational order'.
    std::optional<double> polarity_order, rotational_order;
    double                energy = 0;
    std::size_t           n_bonds = 0;
  };

  // Throws DataError (naming the frame's file) if the frame has no cells or a
  // cell names a junction twice.
  CellFrameStatistics
  cell_statistics(const ParticleData &frame, const CellStatisticsOptions &options);

  // Two samples of a quantity compared as distributions: their quantile
  // functions at max(n_a, n_b) equally spaced probabilities (for equal sizes:
  // the sorted samples against each other), relative L2 and max difference
  // (the L2 one is the 2-Wasserstein distance over the rms of b), and each
  // sample's mean and standard deviation.
  struct DistributionDifference
  {
    double relative_l2 = 0, max_abs = 0, max_relative = 0;
    double mean_a = 0, mean_b = 0, std_a = 0, std_b = 0;
  };

  DistributionDifference
  compare_distributions(const std::vector<double> &a, const std::vector<double> &b);
} // namespace topofem::compare
