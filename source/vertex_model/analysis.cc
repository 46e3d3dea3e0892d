#include <topofem/vertex_model/analysis.h>

#include <cmath>

namespace topofem::vertex_model
{
  Vec3
  rigid_rotation(const std::vector<Vec3> &x, const std::vector<Vec3> &v, const Vec3 &centre)
  {
    double M[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    Vec3   b;
    for (std::size_t m = 0; m < x.size(); ++m)
      {
        const Vec3   d     = x[m] - centre;
        const double r2    = dot(d, d);
        const double r[3] = {d.x, d.y, d.z};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            M[i][j] += (i == j ? r2 : 0.) - r[i] * r[j];
        b += cross(d, v[m]);
      }
    return solve_3x3(M, b);
  }

  FrameAnalysis
  analyse_frame(const Tissue            &tissue,
                const Dynamics          &dynamics,
                const State             &s,
                const std::vector<Vec3> &velocity,
                const CellGeometry      &g)
  {
    FrameAnalysis  r;
    const Network &net = dynamics.network();
    r.omega            = rigid_rotation(s.x, velocity);

    Vec3 rot;
    for (unsigned int a = 0; a < net.n_cells; ++a)
      rot += cross(dynamics.cell_normal(g, a), s.p[a]);
    r.rotational_order = net.n_cells ? norm(rot) / net.n_cells : 0;

    double       align   = 0;
    unsigned int n_inner = 0;
    for (const auto &b : net.bonds)
      if (b.c0 >= 0 && b.c1 >= 0)
        {
          align += dot(s.p[b.c0], s.p[b.c1]);
          ++n_inner;
        }
    r.polarity_order = n_inner ? align / n_inner : 0;

    double sum = 0, sum2 = 0;
    for (unsigned int a = 0; a < net.n_cells; ++a)
      {
        const double q = g.perimeter[a] / std::sqrt(g.area[a]);
        sum += q;
        sum2 += q * q;
      }
    if (net.n_cells)
      {
        r.shape_index_mean = sum / net.n_cells;
        r.shape_index_std  = std::sqrt(std::max(0., sum2 / net.n_cells - r.shape_index_mean * r.shape_index_mean));
      }

    // Winding of p around each interior junction.
    const Mesh &mesh = tissue.mesh;
    for (const auto v : mesh.vertices())
      {
        if (mesh.is_border(v))
          continue;
        const Vec3 n      = normalized(s.x[v]);
        const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const Vec3 t1 = normalized(cross(n, helper)), t2 = cross(n, t1);
        std::vector<double> angles;
        for (const auto h : mesh.halfedges_around_target(mesh.halfedge(v)))
          {
            const auto f = mesh.face(h);
            angles.push_back(std::atan2(dot(s.p[f], t2), dot(s.p[f], t1)));
          }
        // halfedges_around_target turns clockwise seen from outside: reverse
        // the sign so that the winding counts counter-clockwise.
        double total = 0;
        for (std::size_t i = 0; i < angles.size(); ++i)
          {
            double d = angles[(i + 1) % angles.size()] - angles[i];
            d        = std::remainder(d, 2 * M_PI);
            total += d;
          }
        const int w = -static_cast<int>(std::lround(total / (2 * M_PI)));
        if (w != 0)
          {
            ++r.n_defects;
            r.total_winding += w;
          }
      }
    return r;
  }
} // namespace topofem::vertex_model
