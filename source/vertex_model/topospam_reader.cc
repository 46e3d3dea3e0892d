#include <topofem/vertex_model/initial_tissue.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace topofem::vertex_model
{
  namespace
  {
    // Merges points closer than `tolerance` with a hash grid of that spacing
    // (neighbouring buckets are searched, so no pair is missed).
    class PointMerger
    {
    public:
      explicit PointMerger(double tolerance)
        : tol(tolerance)
      {}
      unsigned int
      index(const Vec3 &p)
      {
        const long i = std::lround(std::floor(p.x / tol)), j = std::lround(std::floor(p.y / tol)),
                   k = std::lround(std::floor(p.z / tol));
        for (long a = i - 1; a <= i + 1; ++a)
          for (long b = j - 1; b <= j + 1; ++b)
            for (long c = k - 1; c <= k + 1; ++c)
              {
                const auto it = grid.find({a, b, c});
                if (it == grid.end())
                  continue;
                for (const unsigned int q : it->second)
                  if (norm(points[q] - p) < tol)
                    return q;
              }
        points.push_back(p);
        grid[{i, j, k}].push_back(points.size() - 1);
        return points.size() - 1;
      }
      std::vector<Vec3> points;

    private:
      double                                                            tol;
      std::map<std::tuple<long, long, long>, std::vector<unsigned int>> grid;
    };
  } // namespace

  Tissue
  read_topospam_tissue(const std::filesystem::path &file, const double merge_tolerance,
                       std::vector<std::string> *warnings)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot open the tissue file '" + file.string() + "'");
    unsigned int line_number = 0;
    std::string  line;
    auto         next_line = [&](const std::string &what) {
      while (std::getline(in, line))
        {
          ++line_number;
          if (line.find_first_not_of(" \t\r") != std::string::npos)
            return;
        }
      throw std::runtime_error(file.string() + ": the file ends where " + what + " was expected (line " +
                               std::to_string(line_number + 1) + ")");
    };
    auto fail = [&](const std::string &what) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_number) + ": " + what +
                               " expected, found '" + line + "'");
    };

    next_line("the number of cells");
    long n_cells = -1;
    {
      std::istringstream s(line);
      if (!(s >> n_cells) || n_cells < 4)
        fail("a number of cells (>= 4)");
    }
    if (!(merge_tolerance > 0))
      throw std::runtime_error("the merge tolerance must be > 0 (it is " + std::to_string(merge_tolerance) + ")");
    PointMerger                            merger(merge_tolerance);
    // Not allocated up front: the count is the file's word (found by benchmarks/fuzz: 10^15 cells).
    std::vector<std::vector<unsigned int>> cells;
    for (long c = 0; c < n_cells; ++c)
      {
        next_line("the vertex count of cell " + std::to_string(c));
        long n = -1;
        std::istringstream s(line);
        if (!(s >> n) || n < 3)
          fail("the vertex count (>= 3) of cell " + std::to_string(c));
        std::vector<Vec3> corners;
        for (long i = 0; i < n; ++i)
          {
            next_line("vertex " + std::to_string(i) + " of cell " + std::to_string(c));
            std::istringstream v(line);
            Vec3               p;
            if (!(v >> p.x >> p.y >> p.z))
              fail("three coordinates 'x y z'");
            // The merger's grid index is a long (found by benchmarks/fuzz: 1e10 overflowed it).
            if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) / merge_tolerance > 1e15)
              fail("coordinates below 1e15 merge tolerances (" + std::to_string(1e15 * merge_tolerance) + ")");
            corners.push_back(p);
          }
        // Orient counter-clockwise about the outward direction of the centre.
        Vec3 centre, vector_area;
        for (const Vec3 &p : corners)
          centre += p;
        centre *= 1.0 / n;
        for (long i = 0; i < n; ++i)
          vector_area += cross(corners[i] - centre, corners[(i + 1) % n] - centre);
        if (dot(vector_area, centre) < 0)
          std::reverse(corners.begin(), corners.end());
        cells.emplace_back();
        for (const Vec3 &p : corners)
          cells.back().push_back(merger.index(p));
      }
    // TopoSPAM reads the announced number of cells and ignores the rest (one
    // shipped file, thomson256.txt, has three stray lines at its end): so do
    // we, with a warning.
    unsigned int trailing = 0;
    const unsigned int last_cell_line = line_number;
    while (std::getline(in, line))
      {
        ++line_number;
        if (line.find_first_not_of(" \t\r") != std::string::npos)
          ++trailing;
      }
    if (trailing > 0 && warnings)
      warnings->push_back(file.string() + ": ignored " + std::to_string(trailing) +
                          " non-blank line(s) after line " + std::to_string(last_cell_line) +
                          ", where the " + std::to_string(n_cells) +
                          " cells announced by the first line end (as TopoSPAM does)");

    Tissue t;
    try
      {
        t = Tissue::from_polygons(merger.points, cells);
      }
    catch (const std::exception &e)
      {
        throw std::runtime_error(file.string() + ": " + e.what());
      }
    if (!t.is_closed())
      throw std::runtime_error(file.string() + ": the cells do not close up into a surface "
                               "(some bonds belong to one cell only)");
    const std::string problem = t.check_invariants();
    if (!problem.empty())
      throw std::runtime_error(file.string() + ": " + problem);
    return t;
  }
} // namespace topofem::vertex_model
