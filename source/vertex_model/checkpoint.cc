#include <topofem/core/atomic_file.h>
#include <topofem/vertex_model/checkpoint.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace topofem::vertex_model
{
  namespace
  {
    const std::string magic = "topofem-vertex-model-checkpoint 1";
  }

  void
  write_checkpoint(const std::filesystem::path &file, const Tissue &tissue, const double time,
                   const double dt, const unsigned long step, const unsigned int t1_total,
                   const std::mt19937_64 &rng)
  {
    const Mesh &mesh = tissue.mesh;
    write_file_atomically(file, [&](std::ostream &out) {
      out << std::setprecision(17) << magic << '\n'
          << "time " << time << "\ndt " << dt << "\nstep " << step << "\nT1 " << t1_total << '\n'
          << "junctions " << mesh.number_of_vertices() << '\n';
      for (const auto v : mesh.vertices())
        out << mesh.point(v) << '\n';
      out << "cells " << mesh.number_of_faces() << '\n';
      for (const auto f : mesh.faces())
        {
          out << mesh.degree(f);
          for (const auto v : mesh.vertices_around_face(mesh.halfedge(f)))
            out << ' ' << static_cast<std::size_t>(v);
          out << "  " << tissue.polarity[f] << '\n';
        }
      out << "rng " << rng << '\n';
    });
  }

  Checkpoint
  read_checkpoint(const std::filesystem::path &file)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot open the checkpoint '" + file.string() + "'");
    std::string line;
    auto        fail = [&](const std::string &what) {
      throw std::runtime_error(file.string() + ": not a valid checkpoint (" + what + ")");
    };
    if (!std::getline(in, line) || line != magic)
      fail("first line must be '" + magic + "'");
    Checkpoint  c;
    std::string key;
    std::size_t nv = 0, nc = 0;
    if (!(in >> key >> c.time) || key != "time" || !(in >> key >> c.dt) || key != "dt" ||
        !(in >> key >> c.step) || key != "step" || !(in >> key >> c.t1_total) || key != "T1" ||
        !(in >> key >> nv) || key != "junctions")
      fail("header");
    std::vector<Vec3> x(nv);
    for (Vec3 &p : x)
      if (!(in >> p.x >> p.y >> p.z))
        fail("junction coordinates");
    if (!(in >> key >> nc) || key != "cells")
      fail("cell count");
    std::vector<std::vector<unsigned int>> cells(nc);
    std::vector<Vec3>                      p(nc);
    for (std::size_t a = 0; a < nc; ++a)
      {
        unsigned int m = 0;
        if (!(in >> m) || m < 3)
          fail("cell " + std::to_string(a));
        cells[a].resize(m);
        for (unsigned int &j : cells[a])
          if (!(in >> j) || j >= nv)
            fail("junction index in cell " + std::to_string(a));
        if (!(in >> p[a].x >> p[a].y >> p[a].z))
          fail("polarity of cell " + std::to_string(a));
      }
    if (!(in >> key) || key != "rng" || !std::getline(in, c.rng_state))
      fail("random generator state");
    c.tissue = Tissue::from_polygons(x, cells);
    c.tissue.set_polarities(p);
    return c;
  }
} // namespace topofem::vertex_model
