#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <topofem/compare/cell_statistics.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace topofem::compare
{
  namespace
  {
    using Point = dealii::Point<3>;
    using Vec   = dealii::Tensor<1, 3>;

    // The sphere |x - c|^2 = r^2 that fits the points in the least-squares sense of
    // |x|^2 = 2 c.x + k (linear in c, k; exact for points on a sphere), taken
    // about the points' mean for conditioning.
    Point
    fitted_sphere_centre(const std::vector<Point> &x)
    {
      Point mean;
      for (const Point &p : x)
        mean += p / double(x.size());
      dealii::FullMatrix<double> M(4, 4);
      dealii::Vector<double>     rhs(4), c(4);
      for (const Point &p : x)
        {
          const Vec    y  = p - mean;
          const double r[4] = {2 * y[0], 2 * y[1], 2 * y[2], 1};
          for (unsigned int i = 0; i < 4; ++i)
            {
              for (unsigned int j = 0; j < 4; ++j)
                M(i, j) += r[i] * r[j];
              rhs(i) += r[i] * y.norm_square();
            }
        }
      // Points in a plane leave the centre undetermined: keep the mean then.
      if (std::abs(M.determinant()) < 1e-12 * std::pow(M.frobenius_norm(), 4))
        return mean;
      M.gauss_jordan();
      M.vmult(c, rhs);
      return mean + Vec({c(0), c(1), c(2)});
    }

    // Signed solid angle of the spherical triangle of unit vectors a, b, c (Van Oosterom-Strackee).
    double
    solid_angle(const Vec &a, const Vec &b, const Vec &c)
    {
      return 2 * std::atan2(a * dealii::cross_product_3d(b, c), 1 + a * b + b * c + c * a);
    }

    double
    cell_area(const std::vector<Point> &corners, const Point &centre, const Point &sphere_centre, const double radius,
              const CellAreaMeasure measure)
    {
      const std::size_t n = corners.size();
      double            area = 0;
      Vec               vector_area;
      for (std::size_t i = 0; i < n; ++i)
        {
          const Vec t = dealii::cross_product_3d(corners[i] - centre, corners[(i + 1) % n] - centre) / 2;
          area += t.norm();
          vector_area += t;
        }
      if (measure == CellAreaMeasure::fan)
        return area;
      if (measure == CellAreaMeasure::polygon)
        return vector_area.norm();
      const Vec c = (centre - sphere_centre) / (centre - sphere_centre).norm();
      double    omega = 0;
      for (std::size_t i = 0; i < n; ++i)
        {
          const Vec a = corners[i] - sphere_centre, b = corners[(i + 1) % n] - sphere_centre;
          omega += solid_angle(c, a / a.norm(), b / b.norm());
        }
      return omega * radius * radius;
    }
  } // namespace

  CellFrameStatistics
  cell_statistics(const ParticleData &frame, const CellStatisticsOptions &options)
  {
    if (frame.polygons.empty())
      throw DataError(frame.source + ": the frame has no cells (polygons); cell statistics need a vertex-model "
                                     "frame (TopoSPAM's .json, TopoFEM's tissue .vtp)");
    CellFrameStatistics s;
    s.sphere_centre = fitted_sphere_centre(frame.points);
    double sum = 0, sum2 = 0;
    for (const Point &x : frame.points)
      {
        const double r = x.distance(s.sphere_centre);
        sum += r;
        sum2 += r * r;
      }
    const double n_points = frame.points.size();
    s.radius              = sum / n_points;
    s.radius_std          = std::sqrt(std::max(0.0, sum2 / n_points - s.radius * s.radius));

    std::map<std::pair<unsigned int, unsigned int>, std::vector<unsigned int>> bond_cells;
    double                                                                     energy = 0;
    for (unsigned int a = 0; a < frame.polygons.size(); ++a)
      {
        std::vector<unsigned int> cell = frame.polygons[a];
        std::vector<unsigned int> sorted = cell;
        std::sort(sorted.begin(), sorted.end());
        if (cell.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
          throw DataError(frame.source + ": cell " + std::to_string(a) + " has " + std::to_string(cell.size()) +
                          " junctions, not 3 or more distinct ones");
        std::vector<Point> corners;
        Point              centre;
        for (const unsigned int v : cell)
          {
            corners.push_back(frame.points[v]);
            centre += frame.points[v] / double(cell.size());
          }
        // Counter-clockwise about the outward direction (that of the centre from the sphere's).
        Vec vector_area;
        for (std::size_t i = 0; i < corners.size(); ++i)
          vector_area += dealii::cross_product_3d(corners[i] - centre, corners[(i + 1) % corners.size()] - centre);
        if (vector_area * (centre - s.sphere_centre) < 0)
          {
            std::reverse(corners.begin(), corners.end());
            std::reverse(cell.begin(), cell.end());
          }
        double perimeter = 0;
        for (std::size_t i = 0; i < cell.size(); ++i)
          {
            const unsigned int v = cell[i], w = cell[(i + 1) % cell.size()];
            perimeter += frame.points[v].distance(frame.points[w]);
            bond_cells[{std::min(v, w), std::max(v, w)}].push_back(a);
          }
        const double area = cell_area(corners, centre, s.sphere_centre, s.radius, options.area);
        const double energy_area =
          options.energy_area == options.area ? area :
                                                cell_area(corners, centre, s.sphere_centre, s.radius, options.energy_area);
        energy += options.area_stiffness / 2 * std::pow(energy_area - options.preferred_area, 2) +
                  options.perimeter_stiffness / 2 * perimeter * perimeter;
        s.area.push_back(area);
        s.perimeter.push_back(perimeter);
        s.shape_index.push_back(area > 0 ? perimeter / std::sqrt(area) : 0.0);
        s.neighbours.push_back(cell.size());
        s.cell_centres.push_back(centre);
      }
    s.n_bonds = bond_cells.size();
    for (const auto &[bond, cells] : bond_cells)
      energy += options.bond_tension * frame.points[bond.first].distance(frame.points[bond.second]);
    s.energy = energy;

    std::string polarity = options.polarity_field;
    if (polarity == "auto")
      for (const char *name : {"cells_polarity", "polarity"})
        if (frame.cell_fields.count(name))
          {
            polarity = name;
            break;
          }
    if (polarity != "auto")
      {
        const auto it = frame.cell_fields.find(polarity);
        if (it == frame.cell_fields.end() || it->second.n_components != 3)
          {
            std::string names;
            for (const auto &[name, f] : frame.cell_fields)
              names += (names.empty() ? "" : ", ") + name;
            throw DataError(frame.source + ": no 3-component cell field '" + polarity +
                            "'; the cell fields are: " + (names.empty() ? "(none)" : names));
          }
        const PointField &field = it->second;
        std::vector<Vec>  p(frame.polygons.size());
        for (std::size_t a = 0; a < p.size(); ++a)
          {
            p[a] = Vec({field(a, 0), field(a, 1), field(a, 2)});
            if (p[a].norm() > 0)
              p[a] /= p[a].norm(); // TopoSPAM's |p| = 1 is soft
          }
        double       align = 0;
        unsigned int inner = 0;
        for (const auto &[bond, cells] : bond_cells)
          if (cells.size() == 2)
            {
              align += p[cells[0]] * p[cells[1]];
              ++inner;
            }
        s.polarity_order = inner ? align / inner : 0.0;
        Vec rotation;
        for (std::size_t a = 0; a < p.size(); ++a)
          {
            const Vec n = s.cell_centres[a] - s.sphere_centre;
            rotation += dealii::cross_product_3d(n / n.norm(), p[a]);
          }
        s.rotational_order = rotation.norm() / p.size();
      }
    return s;
  }

  namespace
  {
    // The empirical quantile function of `sorted` at probability q in (0, 1).
    double
    quantile(const std::vector<double> &sorted, const double q)
    {
      const std::size_t k = std::min<std::size_t>(sorted.size() - 1, std::floor(q * sorted.size()));
      return sorted[k];
    }

    void
    mean_and_std(const std::vector<double> &v, double &mean, double &std)
    {
      mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
      double s2 = 0;
      for (const double x : v)
        s2 += (x - mean) * (x - mean);
      std = std::sqrt(s2 / v.size());
    }
  } // namespace

  DistributionDifference
  compare_distributions(const std::vector<double> &a_in, const std::vector<double> &b_in)
  {
    if (a_in.empty() || b_in.empty())
      throw DataError("compare_distributions: an empty sample");
    std::vector<double> a = a_in, b = b_in;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    DistributionDifference r;
    mean_and_std(a, r.mean_a, r.std_a);
    mean_and_std(b, r.mean_b, r.std_b);
    const std::size_t m = std::max(a.size(), b.size());
    double            d2 = 0, b2 = 0, max_b = 0;
    for (std::size_t k = 0; k < m; ++k)
      {
        const double q = (k + 0.5) / m, qa = quantile(a, q), qb = quantile(b, q);
        d2 += (qa - qb) * (qa - qb);
        b2 += qb * qb;
        r.max_abs = std::max(r.max_abs, std::abs(qa - qb));
        max_b     = std::max(max_b, std::abs(qb));
      }
    r.relative_l2  = b2 > 0 ? std::sqrt(d2 / b2) : (d2 > 0 ? INFINITY : 0.0);
    r.max_relative = max_b > 0 ? r.max_abs / max_b : (r.max_abs > 0 ? INFINITY : 0.0);
    return r;
  }
} // namespace topofem::compare
