// Reading every shipped TopoSPAM input file (verification.md §C): each gives a
// closed tissue with the stated number of cells, V - E + F = 2, three-fold
// junctions (Nv = 2 Nc - 4), no inverted cell. Malformed files are rejected
// with a message. Mesh files (OFF) and their duals; the generator.

#include <topofem/vertex_model/initial_tissue.h>

#include "check.h"

#include <filesystem>
#include <fstream>
#include <iomanip>

using namespace topofem::vertex_model;
using namespace vm_test;
namespace fs = std::filesystem;

namespace
{
  bool
  rejects(const std::string &text, const std::string &expect_in_message)
  {
    const fs::path file = fs::temp_directory_path() / "topofem_vm_bad_input.txt";
    std::ofstream(file) << text;
    try
      {
        read_topospam_tissue(file);
      }
    catch (const std::runtime_error &e)
      {
        const bool ok = std::string(e.what()).find(expect_in_message) != std::string::npos;
        if (!ok)
          std::cout << "    message: " << e.what() << '\n';
        return ok;
      }
    return false;
  }
} // namespace

int
main()
{
  const fs::path root = fs::path(TOPOFEM_SOURCE_DIR) / "../shared/reference/topospam/vertex_model/input_files";
  unsigned int   files = 0, good = 0;
  for (const auto &entry : fs::recursive_directory_iterator(root))
    {
      if (!entry.is_regular_file() || entry.path().extension() != ".txt")
        continue;
      ++files;
      unsigned int stated = 0;
      std::ifstream(entry.path()) >> stated;
      try
        {
          const Tissue t   = read_topospam_tissue(entry.path());
          const long   V   = t.n_vertices(), E = t.n_bonds(), F = t.n_cells();
          const bool   ok  = F == long(stated) && V - E + F == 2 && V == 2 * F - 4 &&
                          t.is_closed() && t.check_invariants().empty();
          good += ok;
          if (!ok)
            std::cout << "  FAIL  " << entry.path() << ": Nc " << F << " (stated " << stated << "), V "
                      << V << ", E " << E << ", " << t.check_invariants() << '\n';
        }
      catch (const std::exception &e)
        {
          std::cout << "  FAIL  " << entry.path() << ": " << e.what() << '\n';
        }
    }
  check("every shipped TopoSPAM file reads into a valid closed tissue",
        files > 100 && good == files, std::to_string(good) + " of " + std::to_string(files));

  check("rejects a missing file", [] {
    try
      {
        read_topospam_tissue("/nonexistent/tissue.txt");
      }
    catch (const std::runtime_error &)
      {
        return true;
      }
    return false;
  }());
  const std::string tetra_cell = "3\n1 1 1\n1 -1 -1\n-1 1 -1\n";
  check("rejects too few cells", rejects("5\n" + tetra_cell, "ends where"));
  check("rejects a bad coordinate", rejects("4\n3\n1 1 1\n1 x -1\n", "three coordinates"));
  check("rejects a bad vertex count", rejects("4\n2\n1 1 1\n1 -1 -1\n", "vertex count"));
  {
    // Lines after the announced cells: ignored with a warning (thomson256.txt has three).
    std::vector<std::string> warnings;
    const Tissue t = read_topospam_tissue(root / "thomson/thomson256.txt", 1e-10, &warnings);
    check("thomson256.txt: stray trailing lines ignored with a warning",
          t.n_cells() == 256 && warnings.size() == 1 && warnings[0].find("ignored 3") != std::string::npos,
          warnings.empty() ? "no warning" : warnings[0]);
  }
  check("rejects cells that do not close", rejects("4\n" + tetra_cell + tetra_cell + tetra_cell + tetra_cell, "cell"));

  // A cube as an OFF file: 6 square cells; the dual of an octahedron: 6 squares too.
  {
    const fs::path off = fs::temp_directory_path() / "topofem_vm_cube.off";
    std::ofstream(off) << "OFF\n8 6 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
                          "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
    const Tissue cube = read_mesh_tissue(off, false);
    check("cube OFF: 6 cells, 8 junctions, valid",
          cube.n_cells() == 6 && cube.n_vertices() == 8 && cube.check_invariants().empty(),
          cube.check_invariants());
    const fs::path oct = fs::temp_directory_path() / "topofem_vm_octahedron.off";
    std::ofstream(oct) << "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                          "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
    const Tissue dual = read_mesh_tissue(oct, true);
    check("dual of the octahedron: 6 square cells, 8 junctions, valid",
          dual.n_cells() == 6 && dual.n_vertices() == 8 && dual.check_invariants().empty(),
          dual.check_invariants());
  }

  // The same as gmsh .msh (ASCII): the cube's quadrangles in format 4.1 (node
  // tags from 11, plus a point and a line element and an unused node, which
  // are ignored), the octahedron's triangles in format 2.2 and its dual.
  {
    const fs::path cube41 = fs::temp_directory_path() / "topofem_vm_cube.msh";
    std::ofstream(cube41) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                             "$Nodes\n2 9 11 19\n0 1 0 1\n19\n5 5 5\n2 1 0 8\n11\n12\n13\n14\n15\n16\n17\n18\n"
                             "-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n$EndNodes\n"
                             "$Elements\n3 8 1 8\n0 1 15 1\n1 11\n1 1 1 1\n2 11 12\n2 1 3 6\n"
                             "3 11 14 13 12\n4 15 16 17 18\n5 11 12 16 15\n6 12 13 17 16\n7 13 14 18 17\n8 14 11 15 18\n"
                             "$EndElements\n";
    const Tissue cube = read_mesh_tissue(cube41, false);
    check("cube gmsh 4.1: 6 cells, 8 junctions, valid",
          cube.n_cells() == 6 && cube.n_vertices() == 8 && cube.check_invariants().empty(), cube.check_invariants());
    const fs::path oct22 = fs::temp_directory_path() / "topofem_vm_octahedron.msh";
    std::ofstream(oct22) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n6\n1 1 0 0\n2 -1 0 0\n3 0 1 0\n"
                            "4 0 -1 0\n5 0 0 1\n6 0 0 -1\n$EndNodes\n$Elements\n8\n"
                            "1 2 2 0 1 1 3 5\n2 2 2 0 1 3 2 5\n3 2 2 0 1 2 4 5\n4 2 2 0 1 4 1 5\n"
                            "5 2 2 0 1 3 1 6\n6 2 2 0 1 2 3 6\n7 2 2 0 1 4 2 6\n8 2 2 0 1 1 4 6\n$EndElements\n";
    const Tissue oct = read_mesh_tissue(oct22, false), dual = read_mesh_tissue(oct22, true);
    check("octahedron gmsh 2.2: 8 triangles, 6 junctions, valid",
          oct.n_cells() == 8 && oct.n_vertices() == 6 && oct.check_invariants().empty(), oct.check_invariants());
    check("dual of the gmsh octahedron: 6 cells, 8 junctions, valid",
          dual.n_cells() == 6 && dual.n_vertices() == 8 && dual.check_invariants().empty(), dual.check_invariants());
    const fs::path binary = fs::temp_directory_path() / "topofem_vm_binary.msh";
    std::ofstream(binary) << "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n";
    bool rejected = false;
    try
      {
        read_mesh_tissue(binary, false);
      }
    catch (const std::runtime_error &e)
      {
        rejected = std::string(e.what()).find("binary") != std::string::npos;
      }
    check("binary .msh rejected with a message", rejected);
  }

  // The generator: spherical Voronoi tissues.
  for (const auto dist : {PointDistribution::random, PointDistribution::fibonacci, PointDistribution::repulsion})
    {
      const Tissue t = voronoi_tissue(sphere_points(150, dist, 4));
      check("generated Voronoi tissue (150 cells): Nv = 2 Nc - 4, valid",
            t.n_cells() == 150 && t.n_vertices() == 296 && t.check_invariants().empty(),
            t.check_invariants());
    }
  const auto a = sphere_points(50, PointDistribution::random, 4), b = sphere_points(50, PointDistribution::random, 4),
             c = sphere_points(50, PointDistribution::random, 5);
  check("same seed -> same points, other seed -> other points",
        norm(a[7] - b[7]) == 0 && norm(a[7] - c[7]) > 1e-3);
  return result();
}
