// Benchmark (label "benchmark"), verification.md §C rigidity transition:
// relaxed disordered tissue with energy per cell K/2 (A - A0)^2 + Gamma/2 P^2 + c P
// has mean shape index ~3.81 for p0 = -c/(Gamma sqrt(A0)) below 3.81 and ~p0
// above. In TopoFEM's W, sum_cells c P = 2 c sum_bonds l, i.e. Lambda = 2 c.
// Tissues: Voronoi tissues of Nc = 400 points on the sphere, uniformly random
// (seeded; bonds down to ~1e-4 and small triangles: T1 and T2 transitions
// during the relaxation) and repulsion-relaxed (more ordered), several seeds.
// Coarse: |q - 3.81| < 0.06 for p0 = 3.5, 3.7; |q - p0| < 0.06 for p0 = 3.95, 4.1.
// Argument: the number of seeds (default 2).

#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/vertex_model/relaxer.h>

#include "../../tests/vertex_model/check.h"

#include <cstdlib>
#include <iomanip>

using namespace topofem::vertex_model;
using namespace vm_test;

int
main(int argc, char **argv)
{
  std::cout << std::setprecision(5);
  const unsigned int Nc    = 400;
  const unsigned int seeds = argc > 1 ? std::atoi(argv[1]) : 2;
  for (const PointDistribution d : {PointDistribution::random, PointDistribution::repulsion})
    for (const double p0 : {3.5, 3.7, 3.95, 4.1})
      {
        double q_mean = 0;
        for (unsigned int seed = 1; seed <= seeds; ++seed)
          {
            Tissue       tissue = voronoi_tissue(sphere_points(Nc, d, seed));
            const double R      = std::sqrt(Nc / (4 * M_PI));
            tissue.place_on_sphere(R);
            MechanicalParameters mech;
            mech.area_stiffness      = 1;
            mech.preferred_area      = 1;
            mech.perimeter_stiffness = 0.5;
            mech.bond_tension        = 2 * (-p0 * mech.perimeter_stiffness); // Lambda = 2 c
            RelaxationParameters rp;
            rp.max_iterations     = 40000;
            rp.gradient_tolerance = 1e-7;
            rp.sphere_radius      = R;
            rp.t2_area            = 0.01;
            T1Parameters           t1{0.02, 0.025};
            const RelaxationResult r = relax_tissue(tissue, mech, rp, &t1);
            CellGeometry           g;
            compute_geometry(tissue.network(), tissue.positions(), g);
            double q = 0;
            for (unsigned int a = 0; a < tissue.n_cells(); ++a)
              q += g.perimeter[a] / std::sqrt(g.area[a]);
            q /= tissue.n_cells();
            q_mean += q / seeds;
            std::cout << (d == PointDistribution::random ? "random   " : "repulsion") << " p0 = " << p0
                      << " seed " << seed << ": " << r.iterations << " iterations, " << r.t1_transitions << " T1, "
                      << r.t2_transitions << " T2, " << tissue.n_cells() << " cells, max |grad W| = " << r.gradient_norm
                      << (r.converged ? "" : " (not converged)") << ", mean shape index " << q
                      << ", invariants: " << (tissue.check_invariants().empty() ? "hold" : tissue.check_invariants())
                      << '\n';
          }
        check_close(std::string(d == PointDistribution::random ? "random" : "repulsion") +
                      " tissues, mean shape index, p0 = " + std::to_string(p0),
                    q_mean, p0 < 3.81 ? 3.81 : p0, 0.06);
      }
  return result();
}
