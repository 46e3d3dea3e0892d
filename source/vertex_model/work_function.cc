#include <topofem/vertex_model/work_function.h>

namespace topofem::vertex_model
{
  void
  compute_geometry(const Network &network, const std::vector<Vec3> &x, CellGeometry &g)
  {
    const unsigned int nc = network.n_cells;
    g.area.assign(nc, 0.);
    g.perimeter.assign(nc, 0.);
    g.centre.assign(nc, Vec3{});
    g.vector_area.assign(nc, Vec3{});
    g.volume = 0;
    for (unsigned int a = 0; a < nc; ++a)
      {
        const unsigned int  begin = network.cell_start[a], m = network.n_sides(a);
        const unsigned int *corner = &network.corner_vertex[begin];
        Vec3                c;
        for (unsigned int i = 0; i < m; ++i)
          c += x[corner[i]];
        c *= 1.0 / m;
        double area = 0, perimeter = 0, volume = 0;
        Vec3   vector_area;
        for (unsigned int i = 0; i < m; ++i)
          {
            const Vec3 &xi = x[corner[i]], &xj = x[corner[(i + 1 == m) ? 0 : i + 1]];
            const Vec3  n  = cross(xi - c, xj - c);
            area += 0.5 * norm(n);
            vector_area += 0.5 * n;
            perimeter += norm(xj - xi);
            volume += dot(c, cross(xi, xj)) / 6.0;
          }
        g.area[a]        = area;
        g.perimeter[a]   = perimeter;
        g.centre[a]      = c;
        g.vector_area[a] = vector_area;
        g.volume += volume;
      }
  }

  double
  work_function(const Network              &network,
                const std::vector<Vec3>    &x,
                const MechanicalParameters &p,
                std::vector<Vec3>          *gradient,
                CellGeometry               *geometry)
  {
    CellGeometry local;
    CellGeometry &g = geometry ? *geometry : local;
    compute_geometry(network, x, g);

    const double K = p.area_stiffness, A0 = p.preferred_area, Gamma = p.perimeter_stiffness,
                 Lambda = p.bond_tension;
    const bool lumen = p.lumen_stiffness != 0;
    double     W     = 0;
    for (unsigned int a = 0; a < network.n_cells; ++a)
      W += 0.5 * K * (g.area[a] - A0) * (g.area[a] - A0) + 0.5 * Gamma * g.perimeter[a] * g.perimeter[a];
    for (const auto &b : network.bonds)
      W += Lambda * norm(x[b.v1] - x[b.v0]);
    const double dW_dV = lumen ? p.lumen_stiffness * (g.volume - p.lumen_volume) : 0.;
    if (lumen)
      W += 0.5 * p.lumen_stiffness * (g.volume - p.lumen_volume) * (g.volume - p.lumen_volume);

    if (!gradient)
      return W;
    std::vector<Vec3> &grad = *gradient;
    grad.assign(network.n_vertices, Vec3{});

    for (const auto &b : network.bonds)
      {
        const Vec3 t = Lambda * normalized(x[b.v1] - x[b.v0]);
        grad[b.v1] += t;
        grad[b.v0] -= t;
      }

    for (unsigned int a = 0; a < network.n_cells; ++a)
      {
        const unsigned int  begin = network.cell_start[a], m = network.n_sides(a);
        const unsigned int *corner = &network.corner_vertex[begin];
        const Vec3         &c      = g.centre[a];
        const double        dW_dA  = K * (g.area[a] - A0);
        const double        dW_dL  = Gamma * g.perimeter[a];
        // Derivative with respect to the centre, distributed over the junctions at the end.
        Vec3 d_centre;
        for (unsigned int i = 0; i < m; ++i)
          {
            const unsigned int vi = corner[i], vj = corner[(i + 1 == m) ? 0 : i + 1];
            const Vec3        &xi = x[vi], &xj = x[vj];
            // Fan triangle (c, X_i, X_j): A_t = |n|/2, n = (X_i - c) x (X_j - c), u = n/|n|:
            // dA_t/dX_i = (X_j - c) x u / 2, dA_t/dX_j = u x (X_i - c) / 2,
            // dA_t/dc = u x (X_j - X_i) / 2.
            const Vec3 u = normalized(cross(xi - c, xj - c));
            grad[vi] += (0.5 * dW_dA) * cross(xj - c, u);
            grad[vj] += (0.5 * dW_dA) * cross(u, xi - c);
            d_centre += (0.5 * dW_dA) * cross(u, xj - xi);
            // Perimeter.
            const Vec3 e = dW_dL * normalized(xj - xi);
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
