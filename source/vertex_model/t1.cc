#include <CGAL/boost/graph/Euler_operations.h>

#include <topofem/vertex_model/t1.h>

#include <algorithm>
#include <stdexcept>

namespace topofem::vertex_model
{
  bool
  needs_t1(const Network &network, const std::vector<Vec3> &x, const T1Parameters &parameters)
  {
    const double c2 = parameters.cutoff * parameters.cutoff;
    for (const auto &b : network.bonds)
      {
        const Vec3 d = x[b.v1] - x[b.v0];
        if (dot(d, d) < c2)
          return true;
      }
    return false;
  }

  namespace
  {
    using Halfedge = Mesh::Halfedge_index;
    using Face     = Mesh::Face_index;
    using Vertex   = Mesh::Vertex_index;

    Vec3
    face_centre(const Mesh &mesh, const Face f)
    {
      Vec3         c;
      unsigned int n = 0;
      for (const auto v : mesh.vertices_around_face(mesh.halfedge(f)))
        {
          c += to_vec3(mesh.point(v));
          ++n;
        }
      return (1.0 / n) * c;
    }

    bool
    are_neighbours(const Mesh &mesh, const Face f, const Face g)
    {
      for (const auto h : mesh.halfedges_around_face(mesh.halfedge(f)))
        if (mesh.face(mesh.opposite(h)) == g)
          return true;
      return false;
    }

    bool
    touches(const Mesh &mesh, const Vertex v, const Face f)
    {
      for (const auto g : mesh.halfedges_around_target(mesh.halfedge(v)))
        if (mesh.face(g) == f)
          return true;
      return false;
    }

    void
    set_point(Mesh &mesh, const Vertex v, const Vec3 &x)
    {
      mesh.point(v) = Point(x.x, x.y, x.z);
    }

    // The topological part of a T1 on the edge of h (both ends three-fold):
    // collapses it and splits the four-fold junction so that the new edge lies
    // between the third cells ca (at the source) and cb (at the target).
    // Returns a halfedge of the new edge.
    Halfedge
    exchange(Mesh &mesh, const Halfedge h, const Face ca, const Face cb)
    {
      const Vertex b = mesh.target(h);
      CGAL::Euler::join_vertex(h, mesh);
      Halfedge into_ca, into_cb;
      bool     found_a = false, found_b = false;
      for (const auto g : mesh.halfedges_around_target(mesh.halfedge(b)))
        {
          if (mesh.face(g) == ca)
            into_ca = g, found_a = true;
          if (mesh.face(g) == cb)
            into_cb = g, found_b = true;
        }
      if (!found_a || !found_b)
        throw std::logic_error("T1: the collapsed junction lost one of its cells");
      return CGAL::Euler::split_vertex(into_ca, into_cb, mesh);
    }

    // True if cell f is upright about `outward` (or, if outward is zero, the
    // cell's centre direction): every fan triangle counter-clockwise (fan
    // area), or the vector area outward (polygon area; non-convex cells pass,
    // as they do in W and Tissue::check_invariants).
    bool
    is_upright(const Mesh &mesh, const Face f, const Vec3 &outward, const CellArea cell_area)
    {
      std::vector<Vec3> x;
      Vec3              c;
      for (const auto v : mesh.vertices_around_face(mesh.halfedge(f)))
        {
          x.push_back(to_vec3(mesh.point(v)));
          c += x.back();
        }
      c *= 1.0 / x.size();
      const Vec3 up = norm(outward) > 0 ? outward : c;
      Vec3       vector_area;
      for (std::size_t i = 0; i < x.size(); ++i)
        {
          const Vec3 t = cross(x[i] - c, x[(i + 1) % x.size()] - c);
          if (cell_area == CellArea::fan && dot(t, up) <= 0)
            return false;
          vector_area += t;
        }
      return dot(vector_area, up) > 0;
    }

    // Tries the T1 on the edge of h; returns false if it is not allowed or if
    // it would fold one of the four cells involved (then the mesh is restored).
    bool
    try_t1(Mesh &mesh, const Halfedge h, const T1Parameters &parameters, const double radius)
    {
      const Halfedge o = mesh.opposite(h);
      if (mesh.is_border(h) || mesh.is_border(o))
        return false;
      const Vertex a = mesh.source(h), b = mesh.target(h);
      if (mesh.degree(a) != 3 || mesh.degree(b) != 3)
        return false;
      const Face c1 = mesh.face(h), c2 = mesh.face(o);
      if (mesh.degree(c1) <= 3 || mesh.degree(c2) <= 3)
        return false;
      const Face cb = mesh.face(mesh.opposite(mesh.next(h)));
      const Face ca = mesh.face(mesh.opposite(mesh.prev(h)));
      if (ca == Mesh::null_face() || cb == Mesh::null_face() || ca == cb || ca == c1 ||
          ca == c2 || cb == c1 || cb == c2 || are_neighbours(mesh, ca, cb))
        return false;

      const Vec3 xa = to_vec3(mesh.point(a)), xb = to_vec3(mesh.point(b));
      const Vec3 mid       = 0.5 * (xa + xb);
      const Vec3 toward_c1 = face_centre(mesh, c1) - mid;
      // Surface normal: radial on the sphere, else from the bond and c1's centre.
      const Vec3 normal = radius > 0 ? normalized(mid) : normalized(cross(xb - xa, toward_c1));
      // Direction of the new bond: perpendicular to the old one in the tangent plane.
      const Vec3 d = normalized(cross(normal, xb - xa));

      const Halfedge hnew  = exchange(mesh, h, ca, cb);
      const Vertex   v_old = mesh.target(hnew), v_new = mesh.source(hnew);

      // Each end of the new bond belongs to exactly one of c1, c2.
      const double s         = dot(d, toward_c1) >= 0 ? 1.0 : -1.0;
      Vec3         to_c1     = mid + (0.5 * parameters.opening * s) * d;
      Vec3         to_c2     = mid - (0.5 * parameters.opening * s) * d;
      const bool   old_at_c1 = touches(mesh, v_old, c1);
      if (old_at_c1 == touches(mesh, v_new, c1) || touches(mesh, v_old, c2) == old_at_c1)
        throw std::logic_error("T1: the new junctions do not separate the two cells");
      if (radius > 0)
        {
          to_c1 = radius * normalized(to_c1);
          to_c2 = radius * normalized(to_c2);
        }
      set_point(mesh, v_old, old_at_c1 ? to_c1 : to_c2);
      set_point(mesh, v_new, old_at_c1 ? to_c2 : to_c1);

      const Vec3 up = radius > 0 ? Vec3{} : normal;
      const CellArea area = parameters.cell_area;
      if (is_upright(mesh, c1, up, area) && is_upright(mesh, c2, up, area) && is_upright(mesh, ca, up, area) &&
          is_upright(mesh, cb, up, area))
        return true;

      // Undo: exchange the new bond back (its own third cells are c1 and c2)
      // and restore the positions.
      const Halfedge g     = mesh.face(hnew) == ca ? hnew : mesh.opposite(hnew);
      const Face     end_s = mesh.face(mesh.opposite(mesh.prev(g)));
      const Face     end_t = mesh.face(mesh.opposite(mesh.next(g)));
      const Halfedge back  = exchange(mesh, g, end_s, end_t);
      for (const Vertex v : {mesh.source(back), mesh.target(back)})
        set_point(mesh, v, touches(mesh, v, ca) ? xa : xb);
      return false;
    }
  } // namespace

  unsigned int
  perform_t1_transitions(Tissue &tissue, const T1Parameters &parameters, const double sphere_radius)
  {
    Mesh        &mesh = tissue.mesh;
    unsigned int done = 0;
    {
      const std::string before = tissue.check_invariants();
      if (!before.empty())
        throw std::runtime_error("the tissue is invalid before the T1 transitions (" + before +
                                 "): within one step, between two T1 checks (one per accepted step), a cell "
                                 "folded or a bond shrank through zero. Reduce 'Time step' (explicit Euler) or "
                                 "the tolerance (adaptive integrators) and raise the T1 'Cutoff length'; if it "
                                 "persists at small steps, the traction tears the tissue: lower it or stiffen "
                                 "the cells");
    }
    // Collect candidates first (edges change during the edits), shortest first.
    std::vector<std::pair<double, Mesh::Edge_index>> candidates;
    for (const auto e : mesh.edges())
      {
        const auto   h = mesh.halfedge(e);
        const double l = norm(to_vec3(mesh.point(mesh.target(h))) - to_vec3(mesh.point(mesh.source(h))));
        if (l < parameters.cutoff)
          candidates.emplace_back(l, e);
      }
    std::sort(candidates.begin(), candidates.end());
    for (const auto &[length, e] : candidates)
      {
        if (mesh.is_removed(e))
          continue;
        const auto   h = mesh.halfedge(e);
        const double l = norm(to_vec3(mesh.point(mesh.target(h))) - to_vec3(mesh.point(mesh.source(h))));
        if (l >= parameters.cutoff)
          continue;
        if (try_t1(mesh, h, parameters, sphere_radius))
          ++done;
      }
    tissue.collect_garbage();
    if (done > 0)
      {
        const std::string problem = tissue.check_invariants();
        if (!problem.empty())
          throw std::logic_error("invariant violated after T1 transitions: " + problem);
      }
    return done;
  }
} // namespace topofem::vertex_model
