// Benchmark (label "benchmark"), verification.md §C rigidity transition:
// relaxed disordered tissue (Voronoi of repulsion-relaxed random points: raw
// random points give bonds of length ~1e-4 and triangles that would need T2
// extrusions, not implemented) with energy per cell K/2 (A - A0)^2 + Gamma/2 P^2 + c P
// has mean shape index ~3.81 for p0 = -c/(Gamma sqrt(A0)) below 3.81 and ~p0
// above. In TopoFEM's W, sum_cells c P = 2 c sum_bonds l, i.e. Lambda = 2 c.
// Coarse: |q - 3.81| < 0.06 for p0 = 3.5, 3.7; |q - p0| < 0.06 for p0 = 3.95, 4.1.

#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/vertex_model/relaxer.h>

#include "../../tests/vertex_model/check.h"

#include <iomanip>

using namespace topofem::vertex_model;
using namespace vm_test;

int
main()
{
  std::cout << std::setprecision(5);
  const unsigned int Nc = 400;
  for (const double p0 : {3.5, 3.7, 3.95, 4.1})
    {
      Tissue tissue = voronoi_tissue(sphere_points(Nc, PointDistribution::repulsion, 3));
      const double R = std::sqrt(Nc / (4 * M_PI));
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
      T1Parameters t1{0.02, 0.025};
      const RelaxationResult r = relax_tissue(tissue, mech, rp, &t1);
      CellGeometry g;
      compute_geometry(tissue.network(), tissue.positions(), g);
      double q = 0;
      for (unsigned int a = 0; a < Nc; ++a)
        q += g.perimeter[a] / std::sqrt(g.area[a]);
      q /= Nc;
      std::cout << "p0 = " << p0 << ": " << r.iterations << " iterations, " << r.t1_transitions
                << " T1, max |grad W| = " << r.gradient_norm << ", mean shape index " << q << '\n';
      check_close("mean shape index, p0 = " + std::to_string(p0), q, p0 < 3.81 ? 3.81 : p0, 0.06);
    }
  return result();
}
