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
    const std::string magic = "topofem-vertex-model-checkpoint ";
    const int         format = 2; // 1: cells as polygons; 2: the Surface_mesh's connectivity

    using Vertex   = Mesh::Vertex_index;
    using Halfedge = Mesh::Halfedge_index;
    using Face     = Mesh::Face_index;

    // Reads "key value" and fails unless the key is `key`.
    class CheckpointReader
    {
    public:
      CheckpointReader(std::istream &in, const std::filesystem::path &file)
        : in(in)
        , file(file)
      {}

      [[noreturn]] void
      fail(const std::string &what) const
      {
        throw std::runtime_error(file.string() + ": not a valid checkpoint (" + what + ")");
      }

      template <typename T>
      T
      entry(const std::string &key)
      {
        std::string found;
        T           value{};
        if (!(in >> found >> value) || found != key)
          fail("expected '" + key + "'" + (found.empty() || found == key ? "" : ", found '" + found + "'"));
        return value;
      }

      // A "key count" entry: refused if negative or larger than the file could
      // hold (every record takes at least two bytes), so that a corrupt count
      // never allocates beyond the file.
      std::size_t
      count(const std::string &key)
      {
        const long long n = entry<long long>(key);
        std::error_code error;
        const auto      bytes = std::filesystem::file_size(file, error);
        if (n < 0 || (!error && static_cast<unsigned long long>(n) > bytes / 2))
          fail("'" + key + " " + std::to_string(n) + "' is not a count the file can hold");
        return static_cast<std::size_t>(n);
      }

      template <typename T>
      T
      value(const std::string &what)
      {
        T v{};
        if (!(in >> v))
          fail(what);
        return v;
      }

      Vec3
      vector(const std::string &what)
      {
        Vec3 v;
        if (!(in >> v.x >> v.y >> v.z))
          fail(what);
        return v;
      }

      std::istream               &in;
      const std::filesystem::path file;
    };

    // Format 2: junction, halfedge and cell records rebuild the mesh with the
    // same indices and the same halfedge of every element, after checks that
    // keep every traversal of a corrupt file finite and in range.
    Tissue
    read_connectivity(CheckpointReader &r, std::vector<Vec3> &polarity)
    {
      const auto        nv = r.count("junctions");
      std::vector<Vec3> x(nv);
      std::vector<long> vertex_halfedge(nv);
      for (std::size_t v = 0; v < nv; ++v)
        {
          x[v]               = r.vector("junction " + std::to_string(v));
          vertex_halfedge[v] = r.value<long>("halfedge of junction " + std::to_string(v));
        }
      const auto nh = r.count("halfedges");
      if (nh % 2 != 0)
        r.fail("an odd number of halfedges");
      std::vector<long> target(nh), next(nh), face(nh);
      for (std::size_t h = 0; h < nh; ++h)
        {
          const std::string what = "halfedge " + std::to_string(h);
          target[h]              = r.value<long>(what);
          next[h]                = r.value<long>(what);
          face[h]                = r.value<long>(what);
        }
      const auto        nf = r.count("cells");
      std::vector<long> face_halfedge(nf);
      polarity.resize(nf);
      for (std::size_t f = 0; f < nf; ++f)
        {
          face_halfedge[f] = r.value<long>("halfedge of cell " + std::to_string(f));
          polarity[f]      = r.vector("polarity of cell " + std::to_string(f));
        }

      auto in_range = [](const long i, const std::size_t n) { return i >= 0 && static_cast<std::size_t>(i) < n; };
      std::vector<bool> is_next(nh, false);
      for (std::size_t h = 0; h < nh; ++h)
        {
          if (!in_range(target[h], nv) || !in_range(next[h], nh) || !(face[h] == -1 || in_range(face[h], nf)))
            r.fail("halfedge " + std::to_string(h) + " names a junction, halfedge or cell that does not exist");
          if (is_next[next[h]])
            r.fail("halfedge " + std::to_string(next[h]) + " follows two halfedges");
          is_next[next[h]] = true;
          if (face[next[h]] != face[h])
            r.fail("halfedge " + std::to_string(h) + " and its next belong to different cells");
        }
      for (std::size_t v = 0; v < nv; ++v)
        if (!in_range(vertex_halfedge[v], nh) || target[vertex_halfedge[v]] != static_cast<long>(v))
          r.fail("the halfedge of junction " + std::to_string(v) + " does not end there");
      for (std::size_t f = 0; f < nf; ++f)
        if (!in_range(face_halfedge[f], nh) || face[face_halfedge[f]] != static_cast<long>(f))
          r.fail("the halfedge of cell " + std::to_string(f) + " is not one of its own");

      Tissue t;
      Mesh  &mesh = t.mesh;
      for (const Vec3 &p : x)
        mesh.add_vertex(Point(p.x, p.y, p.z));
      for (std::size_t e = 0; e < nh / 2; ++e)
        mesh.add_edge();
      for (std::size_t f = 0; f < nf; ++f)
        mesh.add_face();
      for (std::size_t h = 0; h < nh; ++h)
        {
          const Halfedge hh(h);
          mesh.set_target(hh, Vertex(target[h]));
          mesh.set_next(hh, Halfedge(next[h]));
          mesh.set_face(hh, face[h] < 0 ? Mesh::null_face() : Face(face[h]));
        }
      for (std::size_t v = 0; v < nv; ++v)
        mesh.set_halfedge(Vertex(v), Halfedge(vertex_halfedge[v]));
      for (std::size_t f = 0; f < nf; ++f)
        mesh.set_halfedge(Face(f), Halfedge(face_halfedge[f]));
      if (!mesh.is_valid(false))
        r.fail("the connectivity is not that of a valid surface mesh");
      return t;
    }

    // Format 1: cells as counter-clockwise junction lists.
    Tissue
    read_polygons(CheckpointReader &r, std::vector<Vec3> &polarity)
    {
      const auto        nv = r.count("junctions");
      std::vector<Vec3> x(nv);
      for (std::size_t v = 0; v < nv; ++v)
        x[v] = r.vector("junction coordinates");
      const auto                             nc = r.count("cells");
      std::vector<std::vector<unsigned int>> cells(nc);
      polarity.resize(nc);
      for (std::size_t a = 0; a < nc; ++a)
        {
          const auto m = r.value<unsigned int>("cell " + std::to_string(a));
          if (m < 3 || m > nv)
            r.fail("cell " + std::to_string(a));
          cells[a].resize(m);
          for (unsigned int &j : cells[a])
            if (!(r.in >> j) || j >= nv)
              r.fail("junction index in cell " + std::to_string(a));
          polarity[a] = r.vector("polarity of cell " + std::to_string(a));
        }
      try
        {
          return Tissue::from_polygons(x, cells);
        }
      catch (const std::runtime_error &e)
        {
          r.fail(e.what());
        }
    }
  } // namespace

  void
  write_checkpoint(const std::filesystem::path &file, const Tissue &tissue, const CheckpointState &state)
  {
    const Mesh &mesh = tissue.mesh;
    if (mesh.has_garbage())
      throw std::logic_error("write_checkpoint: the mesh has garbage");
    auto index = [](const auto element) { return static_cast<long>(static_cast<std::size_t>(element)); };
    write_file_atomically(file, [&](std::ostream &out) {
      out << std::setprecision(17) << magic << format << '\n'
          << "time " << state.time << "\ndt " << state.dt << "\nstep " << state.step << "\nT1 " << state.t1_total
          << "\njunctions " << mesh.number_of_vertices() << '\n';
      for (const auto v : mesh.vertices())
        out << mesh.point(v) << ' ' << index(mesh.halfedge(v)) << '\n';
      out << "halfedges " << mesh.number_of_halfedges() << '\n';
      for (const auto h : mesh.halfedges())
        out << index(mesh.target(h)) << ' ' << index(mesh.next(h)) << ' '
            << (mesh.is_border(h) ? -1 : index(mesh.face(h))) << '\n';
      out << "cells " << mesh.number_of_faces() << '\n';
      for (const auto f : mesh.faces())
        out << index(mesh.halfedge(f)) << "  " << tissue.polarity[f] << '\n';
      out << "rng " << state.rng_state << '\n';
      if (const auto &l = state.loop)
        {
          out << "loop\nlast_dt " << l->last_dt << "\nnext_frame " << l->next_frame << "\nlast_frame_time "
              << l->last_frame_time << "\nmax_torque_residual " << l->max_torque_residual << "\nwall_seconds "
              << l->wall_seconds << "\nintegration_seconds " << l->integration_seconds
              << "\nintegration_cpu_seconds " << l->integration_cpu_seconds << "\nT2 " << l->t2_total
              << "\nT1_since_frame " << l->t1_since_frame << "\nframe " << l->frame << "\nrejected " << l->rejected
              << "\nsteps_at_minimum " << l->steps_at_minimum << "\nforce_evaluations " << l->force_evaluations
              << "\ncell_velocities " << l->cell_velocity.size() << '\n';
          for (const Vec3 &v : l->cell_velocity)
            out << v.x << ' ' << v.y << ' ' << v.z << '\n';
          out << "factorisation " << l->factorised_positions.size() << ' ' << l->factorised_step << ' '
              << l->factorisations << '\n';
          for (const Vec3 &v : l->factorised_positions)
            out << v.x << ' ' << v.y << ' ' << v.z << '\n';
        }
      out << "end\n";
    });
  }

  Checkpoint
  read_checkpoint(const std::filesystem::path &file)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot open the checkpoint '" + file.string() + "'");
    CheckpointReader r(in, file);
    std::string      line;
    if (!std::getline(in, line) || (line != magic + "1" && line != magic + "2"))
      r.fail("first line must be '" + magic + "1' or '" + magic + "2'");
    Checkpoint       c;
    CheckpointState &s = c.state;
    s.time             = r.entry<double>("time");
    s.dt               = r.entry<double>("dt");
    s.step             = r.entry<unsigned long>("step");
    s.t1_total         = r.entry<unsigned int>("T1");
    std::vector<Vec3> polarity;
    c.tissue = line == magic + "1" ? read_polygons(r, polarity) : read_connectivity(r, polarity);
    c.tissue.set_polarities(polarity);
    std::string key;
    if (!(in >> key) || key != "rng" || !std::getline(in, s.rng_state))
      r.fail("random generator state");
    if (line == magic + "1") // ends after the generator state
      return c;
    if (!(in >> key))
      key.clear();
    if (key == "loop")
      {
        LoopState &l           = s.loop.emplace();
        l.last_dt              = r.entry<double>("last_dt");
        l.next_frame           = r.entry<double>("next_frame");
        l.last_frame_time      = r.entry<double>("last_frame_time");
        l.max_torque_residual  = r.entry<double>("max_torque_residual");
        l.wall_seconds         = r.entry<double>("wall_seconds");
        l.integration_seconds  = r.entry<double>("integration_seconds");
        l.integration_cpu_seconds = r.entry<double>("integration_cpu_seconds");
        l.t2_total             = r.entry<unsigned int>("T2");
        l.t1_since_frame       = r.entry<unsigned int>("T1_since_frame");
        l.frame                = r.entry<unsigned int>("frame");
        l.rejected             = r.entry<unsigned int>("rejected");
        l.steps_at_minimum     = r.entry<unsigned int>("steps_at_minimum");
        l.force_evaluations    = r.entry<unsigned long>("force_evaluations");
        const auto n           = r.count("cell_velocities");
        if (n != c.tissue.n_cells())
          r.fail(std::to_string(n) + " cell velocities for " + std::to_string(c.tissue.n_cells()) + " cells");
        l.cell_velocity.resize(n);
        for (Vec3 &v : l.cell_velocity)
          v = r.vector("cell velocity");
        if (!(in >> key))
          key.clear();
        if (key == "factorisation") // Rosenbrock's (absent in older checkpoints: none)
          {
            const auto m = r.value<long long>("factorisation: number of positions");
            if (m != 0 && m != static_cast<long long>(c.tissue.n_vertices()))
              r.fail("factorisation at " + std::to_string(m) + " positions for " +
                     std::to_string(c.tissue.n_vertices()) + " junctions");
            l.factorised_step = r.value<double>("factorisation: step");
            l.factorisations  = r.value<unsigned long>("factorisation: count");
            if (m != 0 && !(l.factorised_step > 0))
              r.fail("factorisation: step " + std::to_string(l.factorised_step) + " is not positive");
            l.factorised_positions.resize(m);
            for (Vec3 &v : l.factorised_positions)
              v = r.vector("factorised position");
            if (!(in >> key))
              key.clear();
          }
      }
    if (key != "end")
      r.fail("the last line must be 'end' (the file is truncated)");
    return c;
  }
} // namespace topofem::vertex_model
