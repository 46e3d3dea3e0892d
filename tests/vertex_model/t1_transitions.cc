// verification.md §C: topology after every T1: V - E + F = 2, every cell >= 3
// sides, no inverted cell (checked inside perform_t1_transitions after each
// transition, and here at the end). One transition in detail: the two cells
// of the bond lose a side, the two cells at its ends gain one and become
// neighbours, the new bond has the opening length. Then a run with large
// traction and many transitions (verification.md §E6).

#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/vertex_model/integrators.h>
#include <topofem/vertex_model/t1.h>

#include "check.h"

#include <iomanip>
#include <random>

using namespace topofem::vertex_model;
using namespace vm_test;

int
main()
{
  std::cout << std::setprecision(8);
  const unsigned int Nc = 120;
  const double       R  = std::sqrt(Nc / (4 * M_PI));
  Tissue             tissue = voronoi_tissue(sphere_points(Nc, PointDistribution::random, 11));
  tissue.place_on_sphere(R);

  // One transition on the shortest bond whose cells have > 3 sides.
  {
    const Mesh &mesh = tissue.mesh;
    double      shortest = 1e300;
    Mesh::Halfedge_index h;
    for (const auto e : mesh.edges())
      {
        const auto g = mesh.halfedge(e);
        const double l = norm(to_vec3(mesh.point(mesh.target(g))) - to_vec3(mesh.point(mesh.source(g))));
        if (l < shortest && mesh.degree(mesh.face(g)) > 4 && mesh.degree(mesh.face(mesh.opposite(g))) > 4)
          shortest = l, h = g;
      }
    const auto c1 = mesh.face(h), c2 = mesh.face(mesh.opposite(h));
    const auto cb = mesh.face(mesh.opposite(mesh.next(h))), ca = mesh.face(mesh.opposite(mesh.prev(h)));
    const unsigned int s1 = mesh.degree(c1), s2 = mesh.degree(c2), sa = mesh.degree(ca), sb = mesh.degree(cb);
    T1Parameters p;
    p.cutoff  = shortest * 1.0001;
    p.opening = 0.5;
    const unsigned int n = perform_t1_transitions(tissue, p, R);
    check("one transition performed", n == 1, std::to_string(n));
    check("bonding cells lose a side", mesh.degree(c1) == s1 - 1 && mesh.degree(c2) == s2 - 1);
    check("end cells gain a side", mesh.degree(ca) == sa + 1 && mesh.degree(cb) == sb + 1);
    bool ab = false, c12 = false;
    double new_length = 0;
    for (const auto g : mesh.halfedges_around_face(mesh.halfedge(ca)))
      {
        if (mesh.face(mesh.opposite(g)) == cb)
          {
            ab         = true;
            new_length = norm(to_vec3(mesh.point(mesh.target(g))) - to_vec3(mesh.point(mesh.source(g))));
          }
      }
    for (const auto g : mesh.halfedges_around_face(mesh.halfedge(c1)))
      c12 = c12 || mesh.face(mesh.opposite(g)) == c2;
    check("end cells become neighbours, bonding cells do not", ab && !c12);
    // The ends are put at mid +- (l/2) d and projected on the sphere: the chord
    // is l / sqrt(1 + (l/2R)^2 ... ) to second order; l/R is small here.
    check_relative("new bond length (opening 0.5)", new_length, 0.5, 0.02);
    check("invariants", tissue.check_invariants().empty(), tissue.check_invariants());
    check("Nv = 2 Nc - 4 kept", tissue.n_vertices() == 2 * Nc - 4);
  }

  // A run with strong random traction: many transitions, invariants after each.
  // (Traction 0.6 tears this tissue for some polarity draws, also at dt = 0.01;
  // 0.4 gives 120-150 transitions for every draw tried.)
  {
    MechanicalParameters mech;
    mech.bond_tension = 0.2;
    ActiveParameters act;
    act.traction             = 0.4;
    act.alignment_rate       = 0.0;
    act.rotational_diffusion = 0.5;
    act.sphere_radius        = R;
    Dynamics d(mech, act);
    d.set_network(tissue.network());
    State           s{tissue.positions(), std::vector<Vec3>(Nc)};
    std::mt19937_64 rng(2);
    std::normal_distribution<double> g(0, 1);
    for (Vec3 &q : s.p)
      q = Vec3{g(rng), g(rng), g(rng)};
    d.project(s);
    ExplicitEuler euler;
    T1Parameters  p{0.1, 0.12};
    unsigned int  total = 0;
    std::string   problem;
    for (unsigned int step = 0; step < 1500 && problem.empty(); ++step)
      {
        euler.step(d, s, 0.05);
        d.apply_noise(s, 0.05, rng);
        if (needs_t1(d.network(), s.x, p))
          {
            tissue.set_positions(s.x);
            tissue.set_polarities(s.p);
            total += perform_t1_transitions(tissue, p, R);
            problem = tissue.check_invariants();
            s.x     = tissue.positions();
            s.p     = tissue.polarities();
            d.set_network(tissue.network());
            d.project(s);
          }
      }
    tissue.set_positions(s.x);
    check("transitions happened in the active run", total >= 20, std::to_string(total) + " transitions");
    check("invariants after the run", tissue.check_invariants().empty(), tissue.check_invariants());
    check("V - E + F = 2", long(tissue.n_vertices()) - long(tissue.n_bonds()) + long(tissue.n_cells()) == 2);
    check("Nv = 2 Nc - 4 (junctions stay three-fold)", tissue.n_vertices() == 2 * Nc - 4);
    unsigned int min_sides = 100;
    for (const auto f : tissue.mesh.faces())
      min_sides = std::min<unsigned int>(min_sides, tissue.mesh.degree(f));
    check("every cell has >= 3 sides", min_sides >= 3, "min " + std::to_string(min_sides));
  }
  return result();
}
