#include <topofem/vertex_model/hessian.h>

#include <algorithm>

namespace topofem::vertex_model
{
  void
  tangent_bases(const std::vector<Vec3> &x, const bool on_sphere, std::vector<JunctionBasis> &bases)
  {
    bases.resize(x.size());
    for (std::size_t m = 0; m < x.size(); ++m)
      {
        JunctionBasis &b = bases[m];
        if (!on_sphere)
          {
            b.dimension = 3;
            b.axis[0] = {1, 0, 0}, b.axis[1] = {0, 1, 0}, b.axis[2] = {0, 0, 1};
            continue;
          }
        const Vec3 n      = normalized(x[m]);
        const Vec3 helper = std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : (std::abs(n.y) < 0.6 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
        b.dimension       = 2;
        b.axis[0]         = normalized(cross(n, helper));
        b.axis[1]         = cross(n, b.axis[0]);
        b.axis[2]         = n;
      }
  }

  namespace
  {
    // The components of v in the junction's basis (the first `dimension`).
    struct Projected
    {
      double c[3] = {0, 0, 0};
    };
    Projected
    project(const JunctionBasis &B, const Vec3 &v)
    {
      Projected p;
      for (unsigned int a = 0; a < B.dimension; ++a)
        p.c[a] = dot(B.axis[a], v);
      return p;
    }
  } // namespace

  void
  gauss_newton_hessian(const Network                    &network,
                       const std::vector<Vec3>          &x,
                       const MechanicalParameters       &parameters,
                       const std::vector<JunctionBasis> &B,
                       const double                      scale,
                       std::vector<HessianEntry>        &entries)
  {
    const double K = parameters.area_stiffness, Gamma = parameters.perimeter_stiffness,
                 Lambda = parameters.bond_tension;
    std::vector<Vec3>      gA, gL, e;
    std::vector<Projected> pA, pL;
    std::vector<double> l;
    for (unsigned int a = 0; a < network.n_cells; ++a)
      {
        const unsigned int  begin = network.cell_start[a], M = network.n_sides(a);
        const unsigned int *corner = &network.corner_vertex[begin];
        const Vec3          c      = cell_centre(network, x, a);
        gA.assign(M, Vec3{});
        gL.assign(M, Vec3{});
        e.resize(M);
        l.resize(M);
        Vec3   d_centre;
        double perimeter = 0;
        Vec3 cell_normal; // the unit vector area (polygon area: every u is it)
        if (parameters.cell_area == CellArea::polygon)
          {
            for (unsigned int i = 0; i < M; ++i)
              cell_normal += cross(x[corner[i]] - c, x[corner[(i + 1 == M) ? 0 : i + 1]] - c);
            cell_normal = normalized(cell_normal);
          }
        for (unsigned int i = 0; i < M; ++i)
          {
            const unsigned int j  = (i + 1 == M) ? 0 : i + 1;
            const Vec3        &xi = x[corner[i]], &xj = x[corner[j]];
            const Vec3         u  = parameters.cell_area == CellArea::polygon ? cell_normal :
                                                                             normalized(cross(xi - c, xj - c));
            gA[i] += 0.5 * cross(xj - c, u);
            gA[j] += 0.5 * cross(u, xi - c);
            d_centre += 0.5 * cross(u, xj - xi);
            l[i] = norm(xj - xi);
            e[i] = normalized(xj - xi);
            gL[j] += e[i];
            gL[i] -= e[i];
            perimeter += l[i];
          }
        d_centre *= 1.0 / M;
        for (unsigned int i = 0; i < M; ++i)
          gA[i] += d_centre;
        // K gA gA^T + Gamma gL gL^T, with the gradients written in the bases once.
        pA.resize(M);
        pL.resize(M);
        for (unsigned int i = 0; i < M; ++i)
          {
            pA[i] = project(B[corner[i]], gA[i]);
            pL[i] = project(B[corner[i]], gL[i]);
          }
        const double cA = scale * K, cL = scale * Gamma;
        for (unsigned int i = 0; i < M; ++i)
          for (unsigned int j = 0; j < M; ++j)
            {
              const unsigned int m = corner[i], n = corner[j], d = B[m].dimension;
              if (m < n)
                continue; // lower triangle only
              for (unsigned int p = 0; p < d; ++p)
                for (unsigned int q = 0; q < d; ++q)
                  if (m > n || p >= q)
                    entries.push_back({d * m + p, d * n + q,
                                       cA * pA[i].c[p] * pA[j].c[q] + cL * pL[i].c[p] * pL[j].c[q]});
            }
        // Bond curvature t/l (I - e e^T): + on (i, i), (j, j), - on (i, j), (j, i);
        // in the bases, B_r^T B_s - (B_r^T e)(B_s^T e)^T.
        for (unsigned int i = 0; i < M; ++i)
          {
            const unsigned int k = begin + i, j = (i + 1 == M) ? 0 : i + 1;
            // A negative tension (Lambda < 0, as in soft tissues) curves W downwards
            // along the bond's normal: left out like K (A - A0) d^2A, so H~ stays
            // positive semi-definite and I + c H~ positive definite.
            const double t =
              std::max(0., Gamma * perimeter + (network.corner_neighbour[k] >= 0 ? 0.5 : 1.0) * Lambda);
            // A bond of zero length or tension adds zeros, so that the entries'
            // pattern and order depend on the network alone.
            const double t_over_l = (t == 0 || l[i] <= 0) ? 0. : t / l[i];
            const unsigned int ends[2] = {corner[i], corner[j]};
            for (unsigned int r = 0; r < 2; ++r)
              for (unsigned int s = 0; s < 2; ++s)
                {
                  const JunctionBasis &Br = B[ends[r]], &Bs = B[ends[s]];
                  const double         f  = scale * (r == s ? 1.0 : -1.0) * t_over_l;
                  if (ends[r] < ends[s])
                    continue; // lower triangle only
                  for (unsigned int p = 0; p < Br.dimension; ++p)
                    for (unsigned int q = 0; q < Bs.dimension; ++q)
                      if (ends[r] > ends[s] || p >= q)
                        entries.push_back({Br.dimension * ends[r] + p, Bs.dimension * ends[s] + q,
                                         f * (dot(Br.axis[p], Bs.axis[q]) -
                                              dot(Br.axis[p], e[i]) * dot(Bs.axis[q], e[i]))});
                }
          }
      }
  }
} // namespace topofem::vertex_model
