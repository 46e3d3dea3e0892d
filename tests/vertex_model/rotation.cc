// verification.md §C: prescribed polarity p = cos a0 e_phi + sin a0 e_theta
// (gamma_p = Dr = 0) rotates the tissue rigidly at
//   Omega = (3 pi/8) (Nc/Nv) F cos(a0) / (xi R),  Nv = 2 Nc - 4   (within 3%);
// a0 = pi/2 gives Omega = 0; reversing F or p reverses Omega. Also: the
// co-rotating polarity keeps the rotation over a run, and the polarity stays of
// unit length and tangent.

#include <topofem/vertex_model/analysis.h>
#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/vertex_model/integrators.h>
#include <topofem/vertex_model/vtp_output.h>

#include "check.h"

#include <iomanip>

using namespace topofem::vertex_model;
using namespace vm_test;

namespace
{
  std::vector<Vec3>
  axisymmetric(const Dynamics &d, const std::vector<Vec3> &x, double a0)
  {
    CellGeometry g;
    compute_geometry(d.network(), x, g);
    std::vector<Vec3> p(g.centre.size());
    for (std::size_t a = 0; a < p.size(); ++a)
      {
        const Vec3 n = d.cell_normal(g, a), e_phi = normalized(cross(Vec3{0, 0, 1}, n));
        p[a]         = std::cos(a0) * e_phi + std::sin(a0) * cross(e_phi, n);
      }
    return p;
  }

  Vec3
  omega_at(Dynamics &d, const State &s)
  {
    State rate;
    d.evaluate(s, rate);
    return rigid_rotation(s.x, rate.x);
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(8);
  const std::string file = std::string(TOPOFEM_SOURCE_DIR) +
                           "/../shared/reference/topospam/vertex_model/input_files/random/200/random200v1.txt";
  for (const std::string source : {"TopoSPAM random200v1", "generated, 400 cells (repulsion)"})
    {
      Tissue tissue = source[0] == 'T' ? read_topospam_tissue(file) :
                                         voronoi_tissue(sphere_points(400, PointDistribution::repulsion, 5));
      const unsigned int Nc = tissue.n_cells(), Nv = tissue.n_vertices();
      std::cout << source << ": Nc = " << Nc << ", Nv = " << Nv << '\n';
      check("Nv = 2 Nc - 4 (three-fold junctions)", Nv == 2 * Nc - 4);
      MechanicalParameters mech;
      mech.bond_tension = 0.2;
      ActiveParameters act;
      act.traction      = 0.02;
      act.friction      = 1.5;
      act.sphere_radius = std::sqrt(Nc * mech.preferred_area / (4 * M_PI));
      tissue.place_on_sphere(act.sphere_radius);
      Dynamics d(mech, act);
      d.set_network(tissue.network());
      const double R = act.sphere_radius;
      auto theory = [&](double F, double a0) {
        return 3 * M_PI / 8 * double(Nc) / Nv * F * std::cos(a0) / (act.friction * R);
      };

      State s{tissue.positions(), {}};
      for (const double a0 : {0.0, M_PI / 4, M_PI / 3})
        {
          s.p           = axisymmetric(d, s.x, a0);
          const Vec3 om = omega_at(d, s);
          check_relative("Omega_z, a0 = " + std::to_string(a0), om.z, theory(act.traction, a0), 0.03);
        }
      const double O0 = theory(act.traction, 0);
      s.p             = axisymmetric(d, s.x, M_PI / 2);
      const Vec3 o90  = omega_at(d, s);
      // The torque about z vanishes exactly; |Omega| is not exactly 0 because
      // sum_a e_phi(a) is not exactly 0 for an irregular tissue.
      check_close("a0 = pi/2: |Omega| / Omega(a0 = 0)", norm(o90) / O0, 0, 0.03);
      check_close("a0 = pi/2: Omega_z / Omega(a0 = 0)", o90.z / O0, 0, 1e-3);

      // Reversals: -F, and p -> -p (a0 -> a0 + pi), give exactly -Omega.
      s.p           = axisymmetric(d, s.x, 0.3);
      const Vec3 o1 = omega_at(d, s);
      for (Vec3 &p : s.p)
        p = -p;
      const Vec3 o2 = omega_at(d, s);
      check_close("p -> -p: |Omega(-p) + Omega(p)| / |Omega|", norm(o1 + o2) / norm(o1), 0, 1e-12);
      ActiveParameters act_r = act;
      act_r.traction         = -act.traction;
      Dynamics dr(mech, act_r);
      dr.set_network(d.network());
      s.p           = axisymmetric(d, s.x, 0.3);
      const Vec3 o3 = omega_at(dr, s);
      check_close("F -> -F: |Omega(-F) + Omega(F)| / |Omega|", norm(o1 + o3) / norm(o1), 0, 1e-12);

      // Co-rotation: for junction velocities v = W x X (a rigid rotation),
      // dp/dt = W x p exactly.
      {
        const Vec3        W{0.3, -0.2, 0.7};
        std::vector<Vec3> v(Nv), dp;
        for (unsigned int m = 0; m < Nv; ++m)
          v[m] = cross(W, s.x[m]);
        d.polarity_rate(s, v, d.geometry(), dp);
        double err = 0;
        for (unsigned int a = 0; a < Nc; ++a)
          err = std::max(err, norm(dp[a] - cross(W, s.p[a])) / norm(W));
        check_close("rigid rotation: max |dp/dt - W x p| / |W|", err, 0, 1e-12);
      }

      // A run with co-rotating polarity (gamma_p = Dr = 0): Omega holds.
      s.p = axisymmetric(d, s.x, 0);
      d.project(s);
      ExplicitEuler integrator;
      for (unsigned int step = 0; step < 50; ++step)
        integrator.step(d, s, 0.2);
      const Vec3 om = omega_at(d, s);
      check_relative("Omega_z after t = 10 with co-rotating polarity", om.z, O0, 0.03);
      double unit = 0, tangent = 0;
      CellGeometry g = d.geometry();
      for (unsigned int a = 0; a < Nc; ++a)
        {
          unit    = std::max(unit, std::abs(norm(s.p[a]) - 1));
          tangent = std::max(tangent, std::abs(dot(s.p[a], d.cell_normal(g, a))));
        }
      check_close("max ||p| - 1|", unit, 0, 1e-12);
      check_close("max |p.n|", tangent, 0, 1e-12);
    }
  // Poincare-Hopf: the polarity e_phi on a sphere has total winding 2 (a +1
  // defect at each pole), and the analysis finds exactly two defects.
  {
    Tissue tissue = voronoi_tissue(sphere_points(300, PointDistribution::repulsion, 9));
    MechanicalParameters mech;
    ActiveParameters     act;
    act.sphere_radius = std::sqrt(300 / (4 * M_PI));
    tissue.place_on_sphere(act.sphere_radius);
    Dynamics d(mech, act);
    d.set_network(tissue.network());
    State s{tissue.positions(), {}};
    s.p = axisymmetric(d, s.x, 0.4);
    State rate;
    d.evaluate(s, rate);
    const FrameAnalysis a = analyse_frame(tissue, d, s, rate.x, d.geometry());
    check("e_phi-like field (a0 = 0.4): total winding 2", a.total_winding == 2, std::to_string(a.total_winding));
    check("... carried by two defects", a.n_defects == 2, std::to_string(a.n_defects));
  }

  // Traction along the elongation axis: a hexagon stretched along x, p mostly
  // along -y but with p.x > 0: sum of the traction = F e_x.
  {
    Tissue            t = regular_polygon_tissue(6, 1.0);
    std::vector<Vec3> x = t.positions();
    for (Vec3 &q : x)
      q.x *= 1.5;
    MechanicalParameters mech;
    ActiveParameters     act;
    act.sphere_constraint = false;
    act.traction          = 0.3;
    act.coupling          = TractionCoupling::elongation;
    Dynamics d(mech, act);
    d.set_network(t.network());
    State s{x, {normalized(Vec3{0.2, -1, 0})}};
    State rate;
    d.evaluate(s, rate);
    Vec3 total;
    for (const Vec3 &f : d.traction())
      total += f;
    check_close("elongation coupling: |sum f - F e_x|", norm(total - Vec3{0.3, 0, 0}), 0, 1e-14);
  }
  return result();
}
