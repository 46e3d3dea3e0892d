// Import of TopoSPAM's spring lattice (the `SpringLattice` CSV files).
#include <topofem/core/input_error.h>
#include <topofem/spring_lattice/lattice_source.h>
#include <topofem/core/input_file.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace topofem::spring_lattice
{
  namespace
  {
    // Rows of a CSV file with a header line, as strings, with their file and line for messages.
    struct Row
    {
      std::string              where; // "file:line"
      std::vector<std::string> cells;

      // Cell k as a number / a node index; std::runtime_error naming the file, line and column
      // otherwise (std::stod and std::stoul threw std::invalid_argument; an empty file crashed:
      // tests/core/fuzz_regressions/spring_lattice).
      double
      number(const std::size_t k) const
      {
        const std::string &c   = cells[k];
        char              *end = nullptr;
        const double       x   = std::strtod(c.c_str(), &end);
        if (c.empty() || end != c.c_str() + c.size() || !std::isfinite(x))
          throw std::runtime_error(where + ": column " + std::to_string(k + 1) + ": '" + c + "' is not a finite number");
        return x;
      }
      unsigned int
      index(const std::size_t k) const
      {
        const std::string &c   = cells[k];
        char              *end = nullptr;
        const long long    i   = std::strtoll(c.c_str(), &end, 10);
        if (c.empty() || end != c.c_str() + c.size() || i < 0 || i > std::numeric_limits<int>::max())
          throw std::runtime_error(where + ": column " + std::to_string(k + 1) + ": '" + c +
                                   "' is not an index (0, 1, 2, ...)");
        return i;
      }
    };

    std::vector<Row>
    read_csv(const std::filesystem::path &file, const std::size_t min_columns)
    {
      std::ifstream in(file);
      if (!in)
        throw std::runtime_error("cannot open '" + file.string() + "'");
      std::vector<Row> rows;
      std::string      line;
      std::getline(in, line); // header
      for (unsigned int number = 2; std::getline(in, line); ++number)
        {
          if (!line.empty() && line.back() == '\r')
            line.pop_back();
          if (line.empty())
            continue;
          Row row{file.string() + ":" + std::to_string(number), {}};
          std::stringstream ss(line);
          for (std::string c; std::getline(ss, c, ',');)
            {
              c.erase(0, c.find_first_not_of(" \t"));
              c.erase(c.find_last_not_of(" \t") + 1);
              row.cells.push_back(c);
            }
          if (row.cells.size() < min_columns)
            throw std::runtime_error(row.where + ": expected " + std::to_string(min_columns) + " columns");
          rows.push_back(std::move(row));
        }
      if (rows.empty())
        throw std::runtime_error(file.string() + ": no rows after the header line");
      return rows;
    }

    class TopoSpamSource : public LatticeSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("TopoSPAM");
        prm.declare_entry("Directory", "",
                          dealii::Patterns::Anything(),
                          "Folder with TopoSPAM's nodes_initial.csv and springs.csv (relative "
                          "paths are relative to the working directory; $TOPOFEM_SOURCE_DIR "
                          "is replaced by TopoFEM's source folder).");
        prm.declare_entry("Use its rest lengths", "true", dealii::Patterns::Bool(),
                          "Keep TopoSPAM's rest lengths (column l0) instead of computing them from "
                          "'Spontaneous deformation'.");
        prm.leave_subsection();
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("TopoSPAM");
        std::string dir = prm.get("Directory");
        keep_rest_lengths = prm.get_bool("Use its rest lengths");
        prm.leave_subsection();
        const std::string key = "$TOPOFEM_SOURCE_DIR";
        if (const auto p = dir.find(key); p != std::string::npos)
          dir.replace(p, key.size(), TOPOFEM_SOURCE_DIR);
        directory = dir;
        for (const char *f : {"nodes_initial.csv", "springs.csv"})
          if (!is_file(directory / f))
            throw InputError("Spring lattice/Lattice/TopoSPAM/Directory",
                             "'" + (directory / f).string() + "' does not exist");
      }

      Lattice
      create(const LatticeOptions &) const override
      {
        Lattice lattice = read_topospam_lattice(directory);
        lattice.has_rest_lengths = keep_rest_lengths;
        return lattice;
      }

    private:
      std::filesystem::path directory;
      bool                  keep_rest_lengths = true;
    };
  } // namespace

  Lattice
  read_topospam_lattice(const std::filesystem::path &directory)
  {
    const auto nodes   = read_csv(directory / "nodes_initial.csv", 5);
    const auto springs = read_csv(directory / "springs.csv", 6);
    Lattice    lattice;
    for (std::size_t k = 0; k < nodes.size(); ++k)
      {
        if (nodes[k].index(0) != k)
          throw std::runtime_error(nodes[k].where + ": IDs must be 0, 1, 2, ... in order");
        lattice.reference.push_back(Vec3{{nodes[k].number(1), nodes[k].number(2), nodes[k].number(3)}});
        lattice.layer.push_back(nodes[k].index(4));
        lattice.normal.push_back(Vec3{{0., 0., 1.}});
      }
    // Layers: bottom nodes first, then the top ones in the same order.
    const unsigned int n = lattice.reference.size();
    lattice.n_layers     = lattice.layer.back() == 1 ? 2 : 1;
    lattice.n_surface    = lattice.n_layers == 2 ? n / 2 : n;
    for (unsigned int i = 0; i < n; ++i)
      if (lattice.layer[i] != (i < lattice.n_surface ? 0u : 1u))
        throw std::runtime_error(nodes[i].where + ": expected the bottom layer (layer 0) first, then as many top "
                                 "nodes (layer 1)");
    for (unsigned int i = 0; i < n; ++i)
      {
        const Vec3 &x = lattice.reference[i];
        lattice.arc_length.push_back(std::hypot(x[0], x[1]));
      }
    if (lattice.n_layers == 2)
      lattice.thickness =
        lattice.reference[lattice.n_surface][2] - lattice.reference[0][2];
    for (const auto &row : springs)
      {
        Spring s;
        s.i           = row.index(0);
        s.j           = row.index(1);
        s.stiffness   = row.number(2);
        s.rest_length = row.number(3);
        const std::string &t = row.cells[5];
        s.type = t.rfind("inplane", 0) == 0 ? SpringType::in_plane :
                 t.rfind("edge", 0) == 0    ? SpringType::vertical :
                                              SpringType::diagonal;
        if (s.i >= n || s.j >= n)
          throw std::runtime_error(row.where + ": node index out of range (the lattice has " + std::to_string(n) +
                                   " nodes)");
        if (s.i == s.j)
          throw std::runtime_error(row.where + ": a spring joins node " + std::to_string(s.i) + " to itself");
        lattice.springs.push_back(s);
      }
    // The triangles of the bottom layer: in-plane triangles of mutual neighbours.
    std::vector<std::vector<unsigned int>> nb(lattice.n_surface);
    for (const Spring &s : lattice.springs)
      if (s.type == SpringType::in_plane && s.i < lattice.n_surface && s.j < lattice.n_surface)
        nb[s.i].push_back(s.j), nb[s.j].push_back(s.i);
    for (auto &v : nb)
      std::sort(v.begin(), v.end());
    for (unsigned int a = 0; a < lattice.n_surface; ++a)
      for (unsigned int b : nb[a])
        if (b > a)
          for (unsigned int c : nb[b])
            if (c > b && std::binary_search(nb[a].begin(), nb[a].end(), c))
              {
                // Orient counter-clockwise seen from +z.
                const Vec3 &pa = lattice.reference[a], &pb = lattice.reference[b],
                           &pc = lattice.reference[c];
                const double cross = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
                if (cross > 0)
                  lattice.triangles.push_back({a, b, c});
                else
                  lattice.triangles.push_back({a, c, b});
              }
    lattice.has_rest_lengths = true;
    return lattice;
  }

  std::vector<Vec3>
  read_topospam_final(const std::filesystem::path &directory, std::vector<Vec3> *forces)
  {
    const auto        rows = read_csv(directory / "nodes_final_topospam.csv", 7);
    std::vector<Vec3> x;
    if (forces)
      forces->clear();
    for (const auto &r : rows)
      {
        x.push_back(Vec3{{r.number(1), r.number(2), r.number(3)}});
        if (forces)
          forces->push_back(Vec3{{r.number(4), r.number(5), r.number(6)}});
      }
    return x;
  }
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_LATTICE_SOURCE(
  "topospam",
  "TopoSPAM's two-layer lattice read from its CSV files (for cross-checks).",
  [] { return std::make_unique<topofem::spring_lattice::TopoSpamSource>(); },
  &topofem::spring_lattice::TopoSpamSource::declare_parameters)
