// Bad input is reported as InputError naming the entry, before anything runs
// (model.h contract); and the lattice sources build valid surfaces
// (Euler characteristic: 2 for the sphere, 1 for disk-like sheets, 0 for the
// annulus; a surface read from an OFF file keeps its vertices and faces).
#include <topofem/core/input_error.h>

#include "model_driver.h"
#include "test_tools.h"

#include <fstream>
#include <set>

using namespace lattice_test;

namespace
{
  std::unique_ptr<SpringLatticeModel>
  parse(const std::string &scene, unsigned int dim = 3)
  {
    dealii::ParameterHandler prm;
    SpringLatticeModel::declare_parameters(prm);
    prm.parse_input_from_string("subsection Spring lattice\n" + scene + "\nend\n");
    auto model = std::make_unique<SpringLatticeModel>(dim);
    model->parse_parameters(prm);
    return model;
  }

  void
  expect_error(const std::string &label, const std::string &scene, const std::string &entry, unsigned dim = 3)
  {
    try
      {
        parse(scene, dim);
        check(label + ": InputError expected", false);
      }
    catch (const topofem::InputError &e)
      {
        check(label + ": InputError at '" + e.entry_path + "' (" + e.what() + ")", e.entry_path == entry);
      }
  }

  int
  euler_characteristic(const Lattice &l)
  {
    std::set<std::pair<unsigned, unsigned>> edges;
    std::set<unsigned>                      vertices;
    for (const auto &t : l.triangles)
      for (unsigned e = 0; e < 3; ++e)
        {
          edges.insert({std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])});
          vertices.insert(t[e]);
        }
    return int(vertices.size()) - int(edges.size()) + int(l.triangles.size());
  }
} // namespace

int
main()
{
  const std::string sd = "Spring lattice/Spontaneous deformation/";
  expect_error("2D", "", "Dimension", 2);
  expect_error("syntax error", "subsection Spontaneous deformation\nsubsection Principal stretches\nset lp = 1 + * r\nend\nend",
               sd + "Principal stretches/lp");
  expect_error("unknown variable", "subsection Spontaneous deformation\nsubsection Principal stretches\nset ln = 1 + q\nend\nend",
               sd + "Principal stretches/ln");
  expect_error("bad constants", "subsection Spontaneous deformation\nset Function constants = a=1, b=x\nend",
               sd + "Function constants");
  expect_error("bad director field", "subsection Spontaneous deformation\nset Director field = 1; y +; 0\nend",
               sd + "Director field");
  expect_error("missing data file",
               "subsection Spontaneous deformation\nset Pattern = data file\nsubsection Data file\nset File name = /nonexistent.csv\nend\nend",
               sd + "Data file/File name");
  expect_error("missing TopoSPAM folder",
               "subsection Lattice\nset Shape = topospam\nsubsection TopoSPAM\nset Directory = /nonexistent\nend\nend",
               "Spring lattice/Lattice/TopoSPAM/Directory");
  expect_error("missing surface file",
               "subsection Lattice\nset Shape = file\nsubsection File\nset File name = /nonexistent.off\nend\nend",
               "Spring lattice/Lattice/File/File name");
  expect_error("annulus radii", "subsection Lattice\nset Shape = annulus\nsubsection Annulus\nset Inner radius = 2\nend\nend",
               "Spring lattice/Lattice/Annulus/Outer radius");
  expect_error("zero thickness", "subsection Lattice\nset Thickness = 0\nend", "Spring lattice/Lattice/Thickness");
  {
    // Negative stretches somewhere on the lattice are found while parsing.
    expect_error("negative stretch",
                 "subsection Spontaneous deformation\nsubsection Principal stretches\nset lp = 1 - 2 * r\nend\nend",
                 sd + "Pattern");
  }

  // Surfaces.
  const auto chi = [](const std::string &lattice) {
    return euler_characteristic(parse("subsection Lattice\nset Layers = 1\n" + lattice + "\nend")->build_lattice());
  };
  check("sphere (Fibonacci): chi = 2", chi("set Shape = sphere\nset Spacing = 0.2") == 2);
  check("sphere (Poisson disk): chi = 2", chi("set Shape = sphere\nset Spacing = 0.2\nset Node placement = poisson disk") == 2);
  check("spherical cap: chi = 1", chi("set Shape = spherical cap\nset Spacing = 0.1") == 1);
  check("disk: chi = 1", chi("set Shape = disk\nset Spacing = 0.1\nset Node placement = poisson disk") == 1);
  check("annulus: chi = 0", chi("set Shape = annulus\nset Spacing = 0.1") == 0);
  {
    // Poisson-disk samples are seeded: same seed, same lattice.
    const std::string s = "subsection Lattice\nset Node placement = poisson disk\nset Seed = 5\nend";
    check("Poisson-disk sampling reproducible with its seed",
          parse(s)->build_lattice().reference == parse(s)->build_lattice().reference);
  }
  {
    // An OFF file: a unit square of two triangles.
    const std::string file = "lattice_inputs_square.off";
    std::ofstream("lattice_inputs_square.off") << "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
    const Lattice l = parse("subsection Lattice\nset Shape = file\nset Layers = 2\nsubsection File\nset File name = " +
                            file + "\nend\nend")
                        ->build_lattice();
    // 5 edges per layer, 4 vertical springs, 2 diagonals per edge.
    check("OFF surface: 4 nodes per layer, 5 + 5 + 4 + 10 springs",
          l.n_surface == 4 && l.triangles.size() == 2 && l.springs.size() == 24);
  }
  {
    // The same square as gmsh ASCII meshes, formats 2.2 and 4.1 (with a
    // point element and an unused node, which are skipped).
    std::ofstream("lattice_inputs_square2.msh")
      << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 9 9 9\n"
         "$EndNodes\n$Elements\n3\n1 15 2 0 1 1\n2 2 2 0 1 1 2 3\n3 2 2 0 1 1 3 4\n$EndElements\n";
    std::ofstream("lattice_inputs_square4.msh")
      << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
         "$EndNodes\n$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n$EndElements\n";
    for (const char *f : {"lattice_inputs_square2.msh", "lattice_inputs_square4.msh"})
      {
        const Lattice l = parse(std::string("subsection Lattice\nset Shape = file\nsubsection File\nset File name = ") +
                                f + "\nend\nend")
                            ->build_lattice();
        check(std::string(f) + ": 4 nodes per layer, 2 triangles, 24 springs, normal +z",
              l.n_surface == 4 && l.triangles.size() == 2 && l.springs.size() == 24 &&
                std::abs(l.normal[0][2] - 1.) < 1e-14);
      }
  }
  return result();
}
