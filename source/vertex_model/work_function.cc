#include <topofem/vertex_model/work_function.h>

namespace topofem::vertex_model
{
  namespace
  {
    // Geometry of all cells; if `corner_u` / `corner_e` are given, also the
    // unit normal of each fan triangle and the unit vector and length of each
    // bond, per corner (reused by the gradient).
    void
    geometry_pass(const Network           &network,
                  const std::vector<Vec3> &x,
                  CellGeometry            &g,
                  bool                     with_volume,
                  CellArea                 cell_area,
                  std::vector<Vec3>       *corner_u,
                  std::vector<Vec3>       *corner_e,
                  std::vector<double>     *corner_l)
    {
      const unsigned int nc = network.n_cells;
      g.area.resize(nc);
      g.perimeter.resize(nc);
      g.centre.resize(nc);
      g.vector_area.resize(nc);
      g.volume = 0;
      if (corner_u)
        {
          corner_u->resize(network.corner_vertex.size());
          corner_e->resize(network.corner_vertex.size());
          corner_l->resize(network.corner_vertex.size());
        }
      for (unsigned int a = 0; a < nc; ++a)
        {
          const unsigned int  begin = network.cell_start[a], m = network.n_sides(a);
          const unsigned int *corner = &network.corner_vertex[begin];
          const Vec3          c      = cell_centre(network, x, a);
          double area = 0, perimeter = 0, volume = 0;
          Vec3   vector_area;
          for (unsigned int i = 0; i < m; ++i)
            {
              const Vec3  &xi = x[corner[i]], &xj = x[corner[(i + 1 == m) ? 0 : i + 1]];
              const Vec3   n  = cross(xi - c, xj - c);
              const double nn = norm(n);
              const Vec3   d  = xj - xi;
              const double l  = norm(d);
              area += 0.5 * nn;
              vector_area += n;
              perimeter += l;
              if (with_volume)
                volume += dot(c, cross(xi, xj));
              if (corner_u)
                {
                  (*corner_u)[begin + i] = nn > 0 ? (1.0 / nn) * n : Vec3{};
                  (*corner_e)[begin + i] = l > 0 ? (1.0 / l) * d : Vec3{};
                  (*corner_l)[begin + i] = l;
                }
            }
          if (cell_area == CellArea::polygon)
            {
              // A = N . (vector area) with N its direction: the gradient is the
              // fan's with every triangle's normal u replaced by N.
              const double nv = norm(vector_area);
              area            = 0.5 * nv;
              if (corner_u)
                for (unsigned int i = 0; i < m; ++i)
                  (*corner_u)[begin + i] = nv > 0 ? (1.0 / nv) * vector_area : Vec3{};
            }
          g.area[a]        = area;
          g.perimeter[a]   = perimeter;
          g.centre[a]      = c;
          g.vector_area[a] = 0.5 * vector_area;
          g.volume += volume / 6.0;
        }
    }
  } // namespace

  void
  compute_geometry(const Network &network, const std::vector<Vec3> &x, CellGeometry &g, const CellArea cell_area)
  {
    geometry_pass(network, x, g, true, cell_area, nullptr, nullptr, nullptr);
  }

  double
  work_function(const Network              &network,
                const std::vector<Vec3>    &x,
                const MechanicalParameters &p,
                std::vector<Vec3>          *gradient,
                CellGeometry               *geometry)
  {
    thread_local CellGeometry        local;
    thread_local std::vector<Vec3>   corner_u, corner_e;
    thread_local std::vector<double> corner_l;
    CellGeometry                    &g     = geometry ? *geometry : local;
    const bool                       lumen = p.lumen_stiffness != 0;
    geometry_pass(network, x, g, lumen, p.cell_area, &corner_u, &corner_e, &corner_l);

    const double K = p.area_stiffness, A0 = p.preferred_area, Gamma = p.perimeter_stiffness,
                 Lambda = p.bond_tension;
    double W = 0;
    for (unsigned int a = 0; a < network.n_cells; ++a)
      W += 0.5 * K * (g.area[a] - A0) * (g.area[a] - A0) + 0.5 * Gamma * g.perimeter[a] * g.perimeter[a];
    // Lambda sum_bonds l_b, as a sum over corners: an interior bond appears in
    // two cells (weight 1/2 each), a border bond in one.
    for (std::size_t k = 0; k < corner_l.size(); ++k)
      W += (network.corner_neighbour[k] >= 0 ? 0.5 : 1.0) * Lambda * corner_l[k];
    const double dW_dV = lumen ? p.lumen_stiffness * (g.volume - p.lumen_volume) : 0.;
    if (lumen)
      W += 0.5 * p.lumen_stiffness * (g.volume - p.lumen_volume) * (g.volume - p.lumen_volume);

    if (!gradient)
      return W;
    std::vector<Vec3> &grad = *gradient;
    grad.assign(network.n_vertices, Vec3{});

    for (unsigned int a = 0; a < network.n_cells; ++a)
      {
        const unsigned int  begin = network.cell_start[a], m = network.n_sides(a);
        const unsigned int *corner = &network.corner_vertex[begin];
        const Vec3         &c      = g.centre[a];
        const double        hA     = 0.5 * K * (g.area[a] - A0); // dW/dA / 2
        const double        dW_dL  = Gamma * g.perimeter[a];
        // Derivative with respect to the centre, distributed over the junctions at the end.
        Vec3 d_centre;
        for (unsigned int i = 0; i < m; ++i)
          {
            const unsigned int k = begin + i, vi = corner[i], vj = corner[(i + 1 == m) ? 0 : i + 1];
            const Vec3        &xi = x[vi], &xj = x[vj];
            // Fan triangle (c, X_i, X_j): A_t = |n|/2, n = (X_i - c) x (X_j - c), u = n/|n|:
            // dA_t/dX_i = (X_j - c) x u / 2, dA_t/dX_j = u x (X_i - c) / 2,
            // dA_t/dc = u x (X_j - X_i) / 2.
            const Vec3 &u = corner_u[k];
            grad[vi] += hA * cross(xj - c, u);
            grad[vj] += hA * cross(u, xi - c);
            d_centre += hA * cross(u, xj - xi);
            // Perimeter and bond tension: d l / d X_j = e = -d l / d X_i.
            const double t = dW_dL + (network.corner_neighbour[k] >= 0 ? 0.5 : 1.0) * Lambda;
            const Vec3   e = t * corner_e[k];
            grad[vj] += e;
            grad[vi] -= e;
            // Volume: d det(c, X_i, X_j) = (X_i x X_j).dc + (X_j x c).dX_i + (c x X_i).dX_j.
            if (lumen)
              {
                grad[vi] += (dW_dV / 6.0) * cross(xj, c);
                grad[vj] += (dW_dV / 6.0) * cross(c, xi);
                d_centre += (dW_dV / 6.0) * cross(xi, xj);
              }
          }
        d_centre *= 1.0 / m;
        for (unsigned int i = 0; i < m; ++i)
          grad[corner[i]] += d_centre;
      }
    return W;
  }
} // namespace topofem::vertex_model
