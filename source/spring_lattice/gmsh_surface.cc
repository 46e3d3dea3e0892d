// Reading triangulated surfaces from gmsh's ASCII .msh files (formats 2.2 and
// 4.1): the 3-node triangles (element type 2) and the nodes they use.
#include <topofem/spring_lattice/lattice_source.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace topofem::spring_lattice
{
  namespace
  {
    // The file's lines with their numbers; every problem is a std::runtime_error naming the file
    // and line. (Before, kept in tests/core/fuzz_regressions/spring_lattice: std::stol threw
    // std::invalid_argument, a negative count std::length_error, huge counts allocated without bound
    // or looped past the end of the file, and a failed read left counts uninitialised.)
    class Lines
    {
    public:
      explicit Lines(const std::filesystem::path &file)
        : file(file)
        , in(file)
      {
        if (!in)
          throw std::runtime_error("cannot open '" + file.string() + "'");
      }

      [[noreturn]] void
      bad(const std::string &what) const
      {
        throw std::runtime_error("'" + file.string() + "' is not a readable gmsh ASCII mesh: line " +
                                 std::to_string(number) + ": " + what);
      }

      // The next line (any), false at the end of the file.
      bool
      next_any(std::string &line)
      {
        if (!std::getline(in, line))
          return false;
        ++number;
        return true;
      }

      // The next non-blank line; the end of the file is an error (`what` was expected).
      std::istringstream
      next(const std::string &what)
      {
        std::string line;
        while (next_any(line))
          if (line.find_first_not_of(" \t\r") != std::string::npos)
            return std::istringstream(line);
        ++number;
        bad("the file ends where " + what + " was expected");
      }

      // n whole numbers from the next line (a count must be >= 0).
      template <std::size_t n>
      std::array<long, n>
      numbers(const std::string &what, const bool counts = false)
      {
        std::istringstream  ss = next(what);
        std::array<long, n> v{};
        for (long &x : v)
          if (!(ss >> x) || (counts && x < 0))
            bad(what + " expected");
        return v;
      }

    private:
      std::filesystem::path file;
      std::ifstream         in;
      unsigned int          number = 0;
    };
  } // namespace

  SampledSurface
  read_gmsh_surface(const std::filesystem::path &file, const double scale)
  {
    Lines                            lines(file);
    double                           version = 0.;
    std::map<long, Vec3>             nodes;
    std::vector<std::array<long, 3>> triangles;
    auto node = [&](const long id, std::istringstream ss) {
      Vec3 x;
      if (!(ss >> x[0] >> x[1] >> x[2]) || !std::isfinite(x.norm()))
        lines.bad("three finite node coordinates expected");
      nodes[id] = scale * x;
    };
    for (std::string line; lines.next_any(line);)
      {
        if (line.rfind("$MeshFormat", 0) == 0)
          {
            std::istringstream ss = lines.next("the format version");
            int                binary = 0;
            if (!(ss >> version >> binary))
              lines.bad("'version file-type data-size' expected");
            if (binary != 0)
              lines.bad("binary files are not supported");
            if (version < 2 || version >= 5)
              lines.bad("format version " + std::to_string(version) + " (2.2 and 4.1 are read)");
          }
        else if (line.rfind("$Nodes", 0) == 0 && version == 0.)
          lines.bad("$Nodes before $MeshFormat");
        else if (line.rfind("$Nodes", 0) == 0)
          {
            if (version < 4)
              {
                const long n = lines.numbers<1>("the number of nodes", true)[0];
                for (long k = 0; k < n; ++k)
                  {
                    std::istringstream ss = lines.next("a node");
                    long               id;
                    if (!(ss >> id))
                      lines.bad("'id x y z' expected");
                    node(id, std::move(ss));
                  }
              }
            else
              {
                const long blocks = lines.numbers<4>("'numEntityBlocks numNodes minTag maxTag'", true)[0];
                for (long b = 0; b < blocks; ++b)
                  {
                    const long        count = lines.numbers<4>("'entityDim entityTag parametric numNodesInBlock'", true)[3];
                    std::vector<long> ids;
                    for (long k = 0; k < count; ++k)
                      ids.push_back(lines.numbers<1>("a node tag")[0]);
                    for (long id : ids)
                      node(id, lines.next("node coordinates"));
                  }
              }
          }
        else if (line.rfind("$Elements", 0) == 0)
          {
            if (version < 4)
              {
                const long n = lines.numbers<1>("the number of elements", true)[0];
                for (long k = 0; k < n; ++k)
                  {
                    std::istringstream ss = lines.next("an element");
                    long               id;
                    int                type, ntags;
                    if (!(ss >> id >> type >> ntags) || ntags < 0)
                      lines.bad("'id type number-of-tags ...' expected");
                    for (int t = 0; t < ntags && ss >> id; ++t)
                      ;
                    if (type == 2)
                      {
                        std::array<long, 3> v;
                        if (!(ss >> v[0] >> v[1] >> v[2]))
                          lines.bad("bad triangle");
                        triangles.push_back(v);
                      }
                  }
              }
            else
              {
                const long blocks = lines.numbers<4>("'numEntityBlocks numElements minTag maxTag'", true)[0];
                for (long b = 0; b < blocks; ++b)
                  {
                    const auto head = lines.numbers<4>("'entityDim entityTag elementType numElementsInBlock'", true);
                    for (long k = 0; k < head[3]; ++k)
                      {
                        std::istringstream  ss = lines.next("an element");
                        long                id;
                        std::array<long, 3> v;
                        if (!(ss >> id))
                          lines.bad("an element tag expected");
                        if (head[2] == 2)
                          {
                            if (!(ss >> v[0] >> v[1] >> v[2]))
                              lines.bad("bad triangle");
                            triangles.push_back(v);
                          }
                      }
                  }
              }
          }
      }
    const auto bad = [&](const std::string &what) {
      throw std::runtime_error("'" + file.string() + "' is not a readable gmsh ASCII mesh: " + what);
    };
    if (triangles.empty())
      bad("no 3-node triangles (element type 2)");

    SampledSurface       s;
    std::map<long, unsigned int> index;
    for (const auto &t : triangles)
      {
        std::array<unsigned int, 3> tri{};
        for (unsigned int k = 0; k < 3; ++k)
          {
            const auto it = nodes.find(t[k]);
            if (it == nodes.end())
              bad("triangle with unknown node " + std::to_string(t[k]));
            auto [pos, inserted] = index.emplace(t[k], s.points.size());
            if (inserted)
              {
                s.points.push_back(it->second);
                s.normals.push_back(Vec3());
              }
            tri[k] = pos->second;
          }
        s.triangles.push_back(tri);
        const Vec3 n = dealii::cross_product_3d(s.points[tri[1]] - s.points[tri[0]],
                                                s.points[tri[2]] - s.points[tri[0]]);
        for (unsigned int v : tri)
          s.normals[v] += n;
      }
    for (unsigned int i = 0; i < s.points.size(); ++i)
      {
        if (s.normals[i].norm() == 0.) // its triangles have no area: no normal (was NaN)
          bad("node " + std::to_string(i) + " lies on degenerate triangles only (zero area)");
        s.normals[i] /= s.normals[i].norm();
        s.arc_length.push_back(s.points[i].norm());
      }
    return s;
  }
} // namespace topofem::spring_lattice
