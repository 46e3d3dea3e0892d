#include <topofem/vertex_model/dynamics.h>

#include <cmath>

namespace topofem::vertex_model
{
  Dynamics::Dynamics(const MechanicalParameters &mechanics, const ActiveParameters &active)
    : mech(mechanics)
    , act(active)
  {}

  void
  Dynamics::set_network(const Network &network)
  {
    net = network;
    cell_velocity.assign(net.n_cells, Vec3{});
  }

  void
  Dynamics::restore(const unsigned long n_evaluations, const std::vector<Vec3> &cell_velocities)
  {
    evaluations   = n_evaluations;
    cell_velocity = cell_velocities;
  }

  namespace
  {
    // Long axis of a cell in its tangent plane (normal n), oriented along p.
    Vec3
    elongation_axis(const Network &net, const std::vector<Vec3> &x, unsigned int a,
                    const Vec3 &c, const Vec3 &n, const Vec3 &p)
    {
      // Tangent basis (t1, t2).
      const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      const Vec3 t1     = normalized(cross(n, helper));
      const Vec3 t2     = cross(n, t1);
      double     s11 = 0, s12 = 0, s22 = 0;
      for (unsigned int k = net.cell_start[a]; k < net.cell_start[a + 1]; ++k)
        {
          const Vec3   r = x[net.corner_vertex[k]] - c;
          const double u = dot(r, t1), w = dot(r, t2);
          s11 += u * u;
          s12 += u * w;
          s22 += w * w;
        }
      const double theta = 0.5 * std::atan2(2 * s12, s11 - s22);
      const Vec3   e     = std::cos(theta) * t1 + std::sin(theta) * t2;
      return dot(e, p) >= 0 ? e : -e;
    }
  } // namespace

  void
  Dynamics::evaluate(const State &s, State &rate)
  {
    ++evaluations;
    const unsigned int nv = net.n_vertices, nc = net.n_cells;
    W = work_function(net, s.x, mech, &gradient, &geom);

    // Traction direction per cell.
    direction.resize(nc);
    for (unsigned int a = 0; a < nc; ++a)
      switch (act.coupling)
        {
          case TractionCoupling::polarity:
            direction[a] = s.p[a];
            break;
          case TractionCoupling::velocity:
            direction[a] = normalized(cell_velocity[a]);
            break;
          case TractionCoupling::elongation:
            direction[a] = elongation_axis(net, s.x, a, geom.centre[a], cell_normal(geom, a), s.p[a]);
            break;
        }

    f_active.assign(nv, Vec3{});
    f_passive.resize(nv);
    for (unsigned int a = 0; a < nc; ++a)
      {
        const Vec3 share = (act.traction / net.n_sides(a)) * direction[a];
        for (unsigned int k = net.cell_start[a]; k < net.cell_start[a + 1]; ++k)
          f_active[net.corner_vertex[k]] += share;
      }

    rate.x.resize(nv);
    const double inv_xi = 1.0 / act.friction;
    Vec3         torque_f, torque_v;
    double       v2 = 0;
    for (unsigned int m = 0; m < nv; ++m)
      {
        f_passive[m] = -gradient[m];
        Vec3 v       = inv_xi * (f_active[m] + f_passive[m]);
        if (act.sphere_constraint)
          v = tangential(v, normalized(s.x[m]));
        rate.x[m] = v;
        torque_f += cross(s.x[m], f_active[m]);
        torque_v += cross(s.x[m], act.friction * v);
        v2 += dot(v, v);
      }
    const double scale = norm(torque_f) + act.friction * std::sqrt(v2 / std::max(nv, 1u)) *
                                            (act.sphere_constraint ? act.sphere_radius : 1.0) * nv;
    torque_error = scale > 0 ? norm(torque_v - torque_f) / scale : 0.;

    polarity_rate(s, rate.x, geom, rate.p);
  }

  void
  Dynamics::polarity_rate(const State &s, const std::vector<Vec3> &velocity, const CellGeometry &g,
                          std::vector<Vec3> &dp_dt)
  {
    const unsigned int nc = net.n_cells;
    cell_velocity.resize(nc);
    dp_dt.assign(nc, Vec3{});
    for (unsigned int a = 0; a < nc; ++a)
      {
        const unsigned int begin = net.cell_start[a], end = net.cell_start[a + 1], m = end - begin;
        const Vec3        &c = g.centre[a];
        Vec3               vc;
        for (unsigned int k = begin; k < end; ++k)
          vc += velocity[net.corner_vertex[k]];
        vc *= 1.0 / m;
        cell_velocity[a] = vc;
        if (!act.dynamic_polarity)
          continue;

        // Least-squares rigid rotation of the cell about its centre:
        // sum_i (|r_i|^2 I - r_i r_i^T) omega = sum_i r_i x u_i.
        double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
        Vec3   b;
        for (unsigned int k = begin; k < end; ++k)
          {
            const unsigned int j = net.corner_vertex[k];
            const Vec3         r = s.x[j] - c, u = velocity[j] - vc;
            sxx += r.x * r.x;
            sxy += r.x * r.y;
            sxz += r.x * r.z;
            syy += r.y * r.y;
            syz += r.y * r.z;
            szz += r.z * r.z;
            b += cross(r, u);
          }
        const double r2      = sxx + syy + szz;
        const double M[3][3] = {{r2 - sxx, -sxy, -sxz}, {-sxy, r2 - syy, -syz}, {-sxz, -syz, r2 - szz}};
        const Vec3 omega = solve_3x3(M, b);
        const Vec3 n     = cell_normal(g, a);
        const Vec3 &p    = s.p[a];
        Vec3        dp   = dot(omega, n) * cross(n, p) - dot(p, cross(omega, n)) * n;

        // Alignment with the neighbours' mean polarity and with the own velocity,
        // projected on the tangent plane and perpendicular to p.
        Vec3 target;
        if (act.alignment_rate != 0)
          {
            Vec3 mean;
            for (unsigned int k = begin; k < end; ++k)
              if (net.corner_neighbour[k] >= 0)
                mean += s.p[net.corner_neighbour[k]];
            target += (act.alignment_rate / m) * mean;
          }
        if (act.velocity_alignment_rate != 0)
          target += act.velocity_alignment_rate * normalized(tangential(vc, n));
        target = tangential(target, n);
        dp += target - dot(target, p) * p;
        dp_dt[a] = dp;
      }
  }

  namespace
  {
    // Outward unit normal of every cell: the direction of its centre (on the
    // sphere) or of its vector area; as Dynamics::cell_normal, but cheaper.
    void
    cell_normals(const Network &net, const std::vector<Vec3> &x, bool sphere, std::vector<Vec3> &normal)
    {
      normal.resize(net.n_cells);
      for (unsigned int a = 0; a < net.n_cells; ++a)
        {
          const unsigned int begin = net.cell_start[a], end = net.cell_start[a + 1];
          Vec3               c;
          for (unsigned int k = begin; k < end; ++k)
            c += x[net.corner_vertex[k]];
          if (!sphere)
            {
              c *= 1.0 / (end - begin);
              Vec3 va;
              for (unsigned int k = begin; k < end; ++k)
                va += cross(x[net.corner_vertex[k]] - c,
                            x[net.corner_vertex[k + 1 == end ? begin : k + 1]] - c);
              c = va;
            }
          normal[a] = normalized(c);
        }
    }
  } // namespace

  void
  Dynamics::project(State &s) const
  {
    if (act.sphere_constraint)
      for (Vec3 &x : s.x)
        x = act.sphere_radius * normalized(x);
    thread_local std::vector<Vec3> normal;
    cell_normals(net, s.x, act.sphere_constraint, normal);
    for (unsigned int a = 0; a < net.n_cells; ++a)
      {
        const Vec3 &n = normal[a];
        const Vec3 t = tangential(s.p[a], n);
        if (norm(t) > 1e-12)
          s.p[a] = normalized(t);
      }
  }

  bool
  Dynamics::cells_upright(const std::vector<Vec3> &x) const
  {
    for (unsigned int a = 0; a < net.n_cells; ++a)
      {
        const unsigned int begin = net.cell_start[a], end = net.cell_start[a + 1];
        Vec3               c, va;
        for (unsigned int k = begin; k < end; ++k)
          c += x[net.corner_vertex[k]];
        c *= 1.0 / (end - begin);
        for (unsigned int k = begin; k < end; ++k)
          va += cross(x[net.corner_vertex[k]] - c, x[net.corner_vertex[k + 1 == end ? begin : k + 1]] - c);
        // On the sphere the outward direction is the centre; an open tissue
        // is only checked for a vanishing vector area.
        if (act.sphere_constraint ? dot(va, c) <= 0 : norm(va) == 0)
          return false;
      }
    return true;
  }

  void
  Dynamics::apply_noise(State &s, const double dt, std::mt19937_64 &rng) const
  {
    if (act.rotational_diffusion <= 0 || !act.dynamic_polarity)
      return;
    std::normal_distribution<double> normal(0.0, 1.0);
    const double                     amplitude = std::sqrt(2 * act.rotational_diffusion * dt);
    thread_local std::vector<Vec3>   normals;
    cell_normals(net, s.x, act.sphere_constraint, normals);
    for (unsigned int a = 0; a < net.n_cells; ++a)
      {
        const double angle = amplitude * normal(rng);
        const Vec3  &n     = normals[a];
        s.p[a]             = std::cos(angle) * s.p[a] + std::sin(angle) * cross(n, s.p[a]);
      }
  }
} // namespace topofem::vertex_model
