#pragma once
// Relaxation of a disordered spherical tissue for the rigidity transition
// (verification.md §C), shared by the CI test and the benchmark. Energy per
// cell K/2 (A - A0)^2 + Gamma/2 P^2 + c P with p0 = -c/(Gamma sqrt(A0)); in
// TopoFEM's W, sum_cells c P = 2 c sum_bonds l, i.e. Lambda = 2 c. Written
// about p0: W = sum_a [K/2 (A_a - A0)^2 + Gamma/2 (P_a - P0)^2] - Nc Gamma P0^2/2,
// so the excess
//   e = W/Nc + Gamma P0^2/2 - K/2 (mean A - A0)^2
//     = (1/Nc) sum_a [K/2 (A_a - mean A)^2 + Gamma/2 (P_a - P0)^2] >= 0
// vanishes exactly when every cell has the mean area and the preferred
// perimeter: the floppy (fluid) ground state. A rigid tissue keeps e > 0
// (cells under tension, P > P0).
// Tissue: spherical Voronoi of Nc uniformly random points (seeded), polygon
// area (smooth for non-convex cells), L-BFGS, T1 on (cutoff 0.02), T2 on.

#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/vertex_model/relaxer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vm_test
{
  using namespace topofem::vertex_model;

  struct RelaxedTissue
  {
    double           p0 = 0;
    unsigned int     cells = 0, iterations = 0, t1 = 0, t2 = 0;
    double           shape_index = 0;      // mean P_a / sqrt(A_a)
    double           fluid_shape_index = 0; // P0 mean(A_a^-1/2): the mean shape index if every P_a = P0
    double           mean_area = 0, mean_perimeter = 0, mean_inverse_area = 0;
    double           excess = 0;           // e above, per cell
    double           perimeter_bound = 0; // mean of 2 sqrt(n tan(pi/n) A_a), a lower bound of mean_perimeter
    double           gradient = 0;
    RelaxationStop   stop = RelaxationStop::iterations;
  };

  // What the relaxation protocol leaves free (the benchmark varies it; the
  // CI test uses the defaults): the perimeter stiffness Gamma (K = A0 = 1, so
  // Bi et al.'s r = K_P / (K_A A0) = Gamma) and the T1 cutoff length (the
  // opening length is 1.25 times it).
  struct RigidityProtocol
  {
    double perimeter_stiffness = 0.5;
    double t1_cutoff           = 0.02;
  };

  inline MechanicalParameters
  rigidity_mechanics(const double p0, const RigidityProtocol &protocol = {})
  {
    MechanicalParameters mech;
    mech.cell_area           = CellArea::polygon;
    mech.area_stiffness      = 1;
    mech.preferred_area      = 1;
    mech.perimeter_stiffness = protocol.perimeter_stiffness;
    mech.bond_tension        = 2 * (-p0 * mech.perimeter_stiffness); // Lambda = 2 c
    return mech;
  }

  // If `relaxed` is given, the relaxed tissue is stored there. `points`: the
  // Voronoi tissue's seed points (uniformly random by default; repulsion:
  // relaxed towards a nearly hexagonal tissue, another preparation).
  inline RelaxedTissue
  relax_random_tissue(const unsigned int Nc, const double p0, const unsigned int seed, const unsigned int max_iterations,
                      Tissue *relaxed = nullptr, const PointDistribution points = PointDistribution::random,
                      const RigidityProtocol &protocol = {})
  {
    Tissue       tissue = voronoi_tissue(sphere_points(Nc, points, seed));
    const double R      = std::sqrt(Nc / (4 * M_PI)); // A0 = 1
    tissue.place_on_sphere(R);
    const MechanicalParameters mech = rigidity_mechanics(p0, protocol);
    RelaxationParameters rp;
    rp.method             = RelaxationMethod::lbfgs;
    rp.max_iterations     = max_iterations;
    rp.gradient_tolerance = 1e-7;
    rp.sphere_radius      = R;
    rp.t2_area            = 0.01;
    const T1Parameters     t1{protocol.t1_cutoff, 1.25 * protocol.t1_cutoff, CellArea::polygon};
    const RelaxationResult r = relax_tissue(tissue, mech, rp, &t1);

    RelaxedTissue out;
    out.p0 = p0;
    CellGeometry  g;
    compute_geometry(tissue.network(), tissue.positions(), g, CellArea::polygon);
    out.cells = tissue.n_cells();
    double inverse_root_area = 0;
    for (unsigned int a = 0; a < out.cells; ++a)
      {
        const unsigned int n = tissue.network().n_sides(a);
        out.shape_index += g.perimeter[a] / std::sqrt(g.area[a]);
        inverse_root_area += 1 / std::sqrt(g.area[a]);
        out.mean_inverse_area += 1 / g.area[a];
        out.mean_area += g.area[a];
        out.mean_perimeter += g.perimeter[a];
        out.perimeter_bound += 2 * std::sqrt(n * std::tan(M_PI / n) * g.area[a]);
      }
    out.shape_index /= out.cells;
    out.mean_area /= out.cells;
    out.mean_inverse_area /= out.cells;
    out.mean_perimeter /= out.cells;
    out.perimeter_bound /= out.cells;
    const double P0       = p0; // sqrt(A0) = 1
    out.fluid_shape_index = P0 * inverse_root_area / out.cells;
    out.excess            = r.energy / out.cells + 0.5 * mech.perimeter_stiffness * P0 * P0 -
                 0.5 * mech.area_stiffness * (out.mean_area - 1) * (out.mean_area - 1);
    out.iterations = r.iterations;
    out.t1         = r.t1_transitions;
    out.t2         = r.t2_transitions;
    out.gradient   = r.gradient_norm;
    out.stop       = r.stop;
    if (relaxed)
      *relaxed = tissue;
    return out;
  }

  // Energy barriers of T1s (Bi et al. 2015): for `n_bonds` bonds of the
  // relaxed tissue (every (bonds/n_bonds)-th), the bond is shrunk
  // quasi-statically to 3/4, 1/2, 1/4 of its length and to 0.02 (its ends
  // held symmetrically about its midpoint, on the sphere), the rest relaxed
  // each time without T1s; the barrier is the largest W rise over that path
  // from the tissue relaxed without T1s. Returns the barriers in units of K A0^2.
  inline std::vector<double>
  t1_barriers(const Tissue &tissue, const double p0, const unsigned int n_bonds, const RigidityProtocol &protocol = {})
  {
    const Network              net  = tissue.network();
    const MechanicalParameters mech = rigidity_mechanics(p0, protocol);
    const double               R    = norm(tissue.positions()[0]);
    RelaxationParameters       rp;
    rp.method             = RelaxationMethod::lbfgs;
    rp.max_iterations     = 1000; // a floppy tissue converges slowly; its barrier is ~0 long before
    rp.gradient_tolerance = 1e-7;
    rp.sphere_radius      = R;
    std::vector<Vec3>   x0 = tissue.positions();
    const double        W0 = relax(net, x0, mech, rp).energy;
    std::vector<double> barriers;
    const unsigned int  stride = std::max<unsigned int>(1, net.bonds.size() / n_bonds);
    for (unsigned int b = 0; b < net.bonds.size() && barriers.size() < n_bonds; b += stride)
      {
        const auto &bond = net.bonds[b];
        std::vector<Vec3> x = x0;
        const Vec3   mid = 0.5 * (x0[bond.v0] + x0[bond.v1]), half = 0.5 * (x0[bond.v1] - x0[bond.v0]);
        const double l0  = 2 * norm(half);
        rp.fixed_junctions = {bond.v0, bond.v1};
        double barrier     = 0;
        for (const double l : {0.75 * l0, 0.5 * l0, 0.25 * l0, 0.02})
          {
            if (l >= l0)
              continue;
            x[bond.v0] = R * normalized(mid - (l / l0) * half);
            x[bond.v1] = R * normalized(mid + (l / l0) * half);
            barrier    = std::max(barrier, relax(net, x, mech, rp).energy - W0);
          }
        barriers.push_back(barrier);
      }
    return barriers;
  }
} // namespace vm_test
