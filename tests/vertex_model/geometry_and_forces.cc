// verification.md §C: regular-polygon geometry and shape indices; the
// finite-difference check of dW/dX; zero net force and torque of the passive
// forces; the torque identity xi sum X x v = sum X x f.

#include <topofem/vertex_model/dynamics.h>
#include <topofem/vertex_model/initial_tissue.h>

#include "check.h"

#include <iomanip>
#include <random>

using namespace topofem::vertex_model;
using namespace vm_test;

int
main()
{
  std::cout << std::setprecision(10);
  std::cout << "Regular n-gons of side l: A = (n/4) l^2 cot(pi/n), P/sqrt(A) = 2 sqrt(n tan(pi/n))\n";
  const double spec_index[] = {4.000, 3.812, 3.722, 3.672}; // verification.md, n = 4..7
  for (unsigned int n = 3; n <= 12; ++n)
    {
      const double l = 0.7;
      Tissue       t = regular_polygon_tissue(n, l);
      CellGeometry g;
      compute_geometry(t.network(), t.positions(), g);
      const double A = n / 4.0 * l * l / std::tan(M_PI / n);
      check_relative("area of the " + std::to_string(n) + "-gon", g.area[0], A, 1e-13);
      check_relative("perimeter of the " + std::to_string(n) + "-gon", g.perimeter[0], n * l, 1e-13);
      CellGeometry polygon;
      compute_geometry(t.network(), t.positions(), polygon, CellArea::polygon);
      check_relative("polygon area of the " + std::to_string(n) + "-gon", polygon.area[0], A, 1e-13);
      const double q = g.perimeter[0] / std::sqrt(g.area[0]);
      check_relative("shape index of the " + std::to_string(n) + "-gon", q, 2 * std::sqrt(n * std::tan(M_PI / n)), 1e-13);
      if (n >= 4 && n <= 7)
        check_close("shape index of the " + std::to_string(n) + "-gon (table)", q, spec_index[n - 4], 5e-4);
    }

  std::cout << "Finite-difference gradient of W (central differences, h = 1e-5)\n";
  Tissue tissue = voronoi_tissue(sphere_points(60, PointDistribution::random, 7));
  const double R = std::sqrt(60 / (4 * M_PI));
  tissue.place_on_sphere(R);
  std::vector<Vec3> x = tissue.positions();
  // Perturb off the sphere as well, so that every direction is exercised.
  std::mt19937_64                        rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Vec3 &p : x)
    p += Vec3{u(rng), u(rng), u(rng)};
  const Network        net = tissue.network();
  MechanicalParameters mech;
  mech.area_stiffness      = 1.3;
  mech.preferred_area      = 0.9;
  mech.bond_tension        = 0.27;
  mech.perimeter_stiffness = 0.11;
  for (const CellArea area : {CellArea::fan, CellArea::polygon})
  for (const bool lumen : {false, true})
    {
      mech.cell_area       = area;
      const std::string variant = std::string(lumen ? " (with lumen term)" : "") +
                                  (area == CellArea::polygon ? " (polygon area)" : "");
      mech.lumen_stiffness = lumen ? 0.05 : 0;
      mech.lumen_volume    = 4.0 / 3 * M_PI * R * R * R * 0.97;
      std::vector<Vec3> grad;
      work_function(net, x, mech, &grad);
      double       max_err = 0, max_grad = 0;
      const double h       = 1e-5;
      for (unsigned int m = 0; m < x.size(); ++m)
        for (int c = 0; c < 3; ++c)
          {
            std::vector<Vec3> xp = x, xm = x;
            double           *pp = c == 0 ? &xp[m].x : c == 1 ? &xp[m].y : &xp[m].z;
            double           *pm = c == 0 ? &xm[m].x : c == 1 ? &xm[m].y : &xm[m].z;
            *pp += h;
            *pm -= h;
            const double fd = (work_function(net, xp, mech) - work_function(net, xm, mech)) / (2 * h);
            const double an = c == 0 ? grad[m].x : c == 1 ? grad[m].y : grad[m].z;
            max_err         = std::max(max_err, std::abs(fd - an));
            max_grad        = std::max(max_grad, std::abs(an));
          }
      check_close("max |dW/dX - FD| / max |dW/dX|" + variant, max_err / max_grad, 0, 1e-6);

      // Rigid-motion invariance: zero net force and torque.
      Vec3   net_force, net_torque;
      double scale = 0;
      for (unsigned int m = 0; m < x.size(); ++m)
        {
          net_force += grad[m];
          net_torque += cross(x[m], grad[m]);
          scale += norm(grad[m]);
        }
      check_close("|sum f| / sum |f| of passive forces" + variant,
                  norm(net_force) / scale, 0, 1e-13);
      check_close("|sum X x f| / (R sum |f|) of passive forces" + variant,
                  norm(net_torque) / (R * scale), 0, 1e-13);
    }

  mech.cell_area = CellArea::fan;
  std::cout << "Torque identity with traction, alignment and the sphere constraint\n";
  {
    mech.lumen_stiffness = 0;
    ActiveParameters act;
    act.traction       = 0.05;
    act.friction       = 1.7;
    act.alignment_rate = 0.1;
    act.sphere_radius  = R;
    Dynamics d(mech, act);
    d.set_network(net);
    State s{tissue.positions(), std::vector<Vec3>(net.n_cells)};
    std::uniform_real_distribution<double> w(-1, 1);
    for (Vec3 &p : s.p)
      p = Vec3{w(rng), w(rng), w(rng)};
    d.project(s);
    State rate;
    d.evaluate(s, rate);
    Vec3 lhs, rhs;
    for (unsigned int m = 0; m < s.x.size(); ++m)
      {
        lhs += cross(s.x[m], act.friction * rate.x[m]);
        rhs += cross(s.x[m], d.traction()[m]);
      }
    check_close("|xi sum X x v - sum X x f| / |sum X x f|", norm(lhs - rhs) / norm(rhs), 0, 1e-12);
    check_close("Dynamics::torque_residual()", d.torque_residual(), 0, 1e-12);
    double tangency = 0;
    for (unsigned int m = 0; m < s.x.size(); ++m)
      tangency = std::max(tangency, std::abs(dot(rate.x[m], normalized(s.x[m]))) / (norm(rate.x[m]) + 1e-300));
    check_close("max |v.n| / |v| (velocities tangent to the sphere)", tangency, 0, 1e-12);
  }
  return result();
}
