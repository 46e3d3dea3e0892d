// Reading triangulated surfaces from gmsh's ASCII .msh files (formats 2.2 and
// 4.1): the 3-node triangles (element type 2) and the nodes they use.
#include <topofem/spring_lattice/lattice_source.h>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace topofem::spring_lattice
{
  namespace
  {
    [[noreturn]] void
    bad(const std::filesystem::path &file, const std::string &what)
    {
      throw std::runtime_error("'" + file.string() + "' is not a readable gmsh ASCII mesh: " + what);
    }

    std::string
    next_line(std::istream &in)
    {
      std::string line;
      while (std::getline(in, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos)
          return line;
      return "";
    }
  } // namespace

  SampledSurface
  read_gmsh_surface(const std::filesystem::path &file, const double scale)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot open '" + file.string() + "'");
    double                                    version = 0.;
    std::map<long, Vec3>                      nodes;
    std::vector<std::array<long, 3>>          triangles;
    for (std::string line; std::getline(in, line);)
      {
        if (line.rfind("$MeshFormat", 0) == 0)
          {
            std::istringstream ss(next_line(in));
            int                binary = 0;
            ss >> version >> binary;
            if (binary != 0)
              bad(file, "binary files are not supported");
            if (version < 2 || version >= 5)
              bad(file, "format version " + std::to_string(version));
          }
        else if (line.rfind("$Nodes", 0) == 0)
          {
            if (version < 4)
              {
                const long n = std::stol(next_line(in));
                for (long k = 0; k < n; ++k)
                  {
                    std::istringstream ss(next_line(in));
                    long               id;
                    Vec3               x;
                    if (!(ss >> id >> x[0] >> x[1] >> x[2]))
                      bad(file, "bad node line");
                    nodes[id] = scale * x;
                  }
              }
            else
              {
                std::istringstream head(next_line(in));
                long               blocks, n;
                head >> blocks >> n;
                for (long b = 0; b < blocks; ++b)
                  {
                    std::istringstream bh(next_line(in));
                    int                dim, tag, parametric;
                    long               count;
                    bh >> dim >> tag >> parametric >> count;
                    std::vector<long> ids(count);
                    for (long &id : ids)
                      id = std::stol(next_line(in));
                    for (long id : ids)
                      {
                        std::istringstream ss(next_line(in));
                        Vec3               x;
                        if (!(ss >> x[0] >> x[1] >> x[2]))
                          bad(file, "bad node coordinates");
                        nodes[id] = scale * x;
                      }
                  }
              }
          }
        else if (line.rfind("$Elements", 0) == 0)
          {
            if (version < 4)
              {
                const long n = std::stol(next_line(in));
                for (long k = 0; k < n; ++k)
                  {
                    std::istringstream ss(next_line(in));
                    long               id;
                    int                type, ntags;
                    ss >> id >> type >> ntags;
                    for (int t = 0; t < ntags; ++t)
                      ss >> id;
                    if (type == 2)
                      {
                        std::array<long, 3> v;
                        if (!(ss >> v[0] >> v[1] >> v[2]))
                          bad(file, "bad triangle");
                        triangles.push_back(v);
                      }
                  }
              }
            else
              {
                std::istringstream head(next_line(in));
                long               blocks, n;
                head >> blocks >> n;
                for (long b = 0; b < blocks; ++b)
                  {
                    std::istringstream bh(next_line(in));
                    int                dim, tag, type;
                    long               count;
                    bh >> dim >> tag >> type >> count;
                    for (long k = 0; k < count; ++k)
                      {
                        std::istringstream ss(next_line(in));
                        long               id;
                        std::array<long, 3> v;
                        ss >> id;
                        if (type == 2)
                          {
                            if (!(ss >> v[0] >> v[1] >> v[2]))
                              bad(file, "bad triangle");
                            triangles.push_back(v);
                          }
                      }
                  }
              }
          }
      }
    if (triangles.empty())
      bad(file, "no 3-node triangles (element type 2)");

    SampledSurface       s;
    std::map<long, unsigned int> index;
    for (const auto &t : triangles)
      {
        std::array<unsigned int, 3> tri{};
        for (unsigned int k = 0; k < 3; ++k)
          {
            const auto it = nodes.find(t[k]);
            if (it == nodes.end())
              bad(file, "triangle with unknown node " + std::to_string(t[k]));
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
        s.normals[i] /= s.normals[i].norm();
        s.arc_length.push_back(s.points[i].norm());
      }
    return s;
  }
} // namespace topofem::spring_lattice
