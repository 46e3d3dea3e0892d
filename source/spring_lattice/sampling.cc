// Node placement in planar regions: a regular triangular lattice or a seeded
// Poisson-disk sample (Bridson, SIGGRAPH 2007 sketch), both after the points
// of the outline, so that boundaries are sampled evenly.
#include <topofem/spring_lattice/lattice_source.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace topofem::spring_lattice
{
  namespace
  {
    // Uniform background grid of cell size `cell` for near-neighbour queries.
    class PointGrid
    {
    public:
      explicit PointGrid(double cell)
        : cell(cell)
      {}

      void
      insert(const std::array<double, 2> &p)
      {
        cells[key(p[0], p[1])].push_back(points.size());
        points.push_back(p);
      }

      // Is any stored point closer than `distance` (<= cell) to p?
      bool
      any_within(const std::array<double, 2> &p, double distance) const
      {
        const long ix = std::floor(p[0] / cell), iy = std::floor(p[1] / cell);
        for (long a = ix - 1; a <= ix + 1; ++a)
          for (long b = iy - 1; b <= iy + 1; ++b)
            {
              const auto it = cells.find(pack(a, b));
              if (it == cells.end())
                continue;
              for (std::size_t k : it->second)
                {
                  const double dx = points[k][0] - p[0], dy = points[k][1] - p[1];
                  if (dx * dx + dy * dy < distance * distance)
                    return true;
                }
            }
        return false;
      }

      std::vector<std::array<double, 2>> points;

    private:
      static long long
      pack(long a, long b)
      {
        return (static_cast<long long>(a) << 32) ^ (static_cast<long long>(b) & 0xffffffffLL);
      }
      long long
      key(double x, double y) const
      {
        return pack(std::floor(x / cell), std::floor(y / cell));
      }
      double                                               cell;
      std::unordered_map<long long, std::vector<std::size_t>> cells;
    };
  } // namespace

  std::vector<std::array<double, 2>>
  circle_points(const double radius, const double spacing)
  {
    const unsigned int n = std::max(3., std::round(2. * M_PI * radius / spacing));
    std::vector<std::array<double, 2>> p;
    for (unsigned int k = 0; k < n; ++k)
      p.push_back({radius * std::cos(2. * M_PI * k / n), radius * std::sin(2. * M_PI * k / n)});
    return p;
  }

  std::vector<std::array<double, 2>>
  sample_planar_region(const std::function<bool(double, double)> &inside,
                       const std::array<double, 4>                &box,
                       const std::vector<std::array<double, 2>>   &boundary,
                       const double                                h,
                       const std::string                          &placement,
                       const unsigned int                          seed)
  {
    if (!(h > 0.))
      throw std::invalid_argument("the node spacing must be positive");
    PointGrid grid(h);
    for (const auto &p : boundary)
      grid.insert(p);
    const std::size_t n_boundary = grid.points.size();
    // Interior points keep this distance from the outline: closer ones would
    // make slivers with it.
    const double margin = 0.6 * h;
    const auto   far_from_boundary = [&](const std::array<double, 2> &p) {
      // only the outline points are in the grid while this is used for the lattice
      return !grid.any_within(p, margin);
    };

    if (placement == "triangular")
      {
        // Rows of spacing h sqrt(3)/2, every other row shifted by h/2; a node at the origin.
        const double dy = h * std::sqrt(3.) / 2.;
        const long   j0 = std::floor(box[2] / dy) - 1, j1 = std::ceil(box[3] / dy) + 1;
        const long   i0 = std::floor(box[0] / h) - 2, i1 = std::ceil(box[1] / h) + 2;
        std::vector<std::array<double, 2>> lattice;
        for (long j = j0; j <= j1; ++j)
          for (long i = i0; i <= i1; ++i)
            {
              const std::array<double, 2> p{(i + 0.5 * (std::abs(j) % 2)) * h, j * dy};
              if (inside(p[0], p[1]) && far_from_boundary(p))
                lattice.push_back(p);
            }
        for (const auto &p : lattice)
          grid.insert(p);
      }
    else if (placement == "poisson disk")
      {
        // Bridson's algorithm: grow from active points by trial points in the
        // annulus [h, 2h]; 30 trials each. Minimum distance h between points.
        std::mt19937                           rng(seed);
        std::uniform_real_distribution<double> u(0., 1.);
        std::vector<std::size_t>               active;
        // Start from a point near the centre of the box (or the first inside one).
        std::array<double, 2> start{0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3])};
        for (unsigned int t = 0; t < 10000 && !(inside(start[0], start[1]) && !grid.any_within(start, h)); ++t)
          start = {box[0] + u(rng) * (box[1] - box[0]), box[2] + u(rng) * (box[3] - box[2])};
        if (inside(start[0], start[1]) && !grid.any_within(start, h))
          {
            active.push_back(grid.points.size());
            grid.insert(start);
          }
        for (std::size_t k = 0; k < n_boundary; ++k)
          active.push_back(k);
        while (!active.empty())
          {
            const std::size_t slot = std::min<std::size_t>(active.size() - 1, u(rng) * active.size());
            const auto        base = grid.points[active[slot]];
            bool              found = false;
            for (unsigned int t = 0; t < 30; ++t)
              {
                const double rho = h * (1. + u(rng)), phi = 2. * M_PI * u(rng);
                const std::array<double, 2> p{base[0] + rho * std::cos(phi), base[1] + rho * std::sin(phi)};
                if (p[0] < box[0] || p[0] > box[1] || p[1] < box[2] || p[1] > box[3] ||
                    !inside(p[0], p[1]) || grid.any_within(p, h))
                  continue;
                active.push_back(grid.points.size());
                grid.insert(p);
                found = true;
                break;
              }
            if (!found)
              {
                active[slot] = active.back();
                active.pop_back();
              }
          }
      }
    else
      throw std::invalid_argument("unknown node placement '" + placement + "'");
    return grid.points;
  }
} // namespace topofem::spring_lattice
