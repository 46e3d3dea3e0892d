// libFuzzer target for the spring lattice's readers (source/spring_lattice/): TopoSPAM's lattice
// ("#topospam", the default: parts nodes_initial.csv, springs.csv, nodes_final_topospam.csv split
// at "----8<----" lines; read_topospam_lattice and read_topospam_final) and surface files
// (read_surface_file: our gmsh ASCII .msh reader, gmsh_surface.cc, and CGAL's OFF/OBJ/PLY/STL
// readers; "#msh", "#off", ...). Documented error: std::runtime_error.
#include <topofem/spring_lattice/lattice_source.h>

#include "fuzz_reader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  using namespace topofem::spring_lattice;
  static const std::vector<std::string> choices = {"topospam", "msh", "off", "obj", "ply", "stl"};
  const topofem::fuzz::Input input = topofem::fuzz::split_input(data, size, choices);
  try
    {
      if (input.choice == "topospam")
        {
          const char *names[] = {"nodes_initial.csv", "springs.csv", "nodes_final_topospam.csv"};
          for (std::size_t k = 0; k < 3; ++k)
            topofem::fuzz::write_file(names[k], k < input.parts.size() ? input.parts[k] : std::string());
          const Lattice lattice = read_topospam_lattice(topofem::fuzz::work_directory());
          for (const auto &t : lattice.triangles)
            for (const unsigned int v : t)
              if (v >= lattice.reference.size())
                __builtin_trap();
          std::vector<Vec3> forces;
          (void)read_topospam_final(topofem::fuzz::work_directory(), &forces);
        }
      else
        {
          const SampledSurface s = read_surface_file(topofem::fuzz::write_file("surface." + input.choice, input.parts[0]), 1.0);
          for (const auto &t : s.triangles)
            for (const unsigned int v : t)
              if (v >= s.points.size())
                __builtin_trap();
        }
    }
  catch (const std::runtime_error &)
    {
      // the documented way to reject a file
    }
  return 0;
}
