// libFuzzer target for the vertex model's initial-tissue readers (source/vertex_model/): the
// TopoSPAM cell file (read_topospam_tissue, "#txt", the default) and mesh files
// (read_mesh_tissue: our gmsh ASCII .msh reader, and CGAL's OFF/OBJ/PLY/STL readers; "#msh",
// "#off", ...; "#dual.msh" etc. read the dual of the triangulation).
// Documented error: std::runtime_error (the model turns it into an InputError on the entry).
#include <topofem/vertex_model/initial_tissue.h>

#include "fuzz_reader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  using namespace topofem::vertex_model;
  static const std::vector<std::string> choices = {"txt", "msh", "dual.msh", "off", "dual.off", "obj", "ply", "stl"};
  const topofem::fuzz::Input input = topofem::fuzz::split_input(data, size, choices);
  const bool dual = input.choice.rfind("dual.", 0) == 0;
  const auto file = topofem::fuzz::write_file("tissue." + input.choice.substr(dual ? 5 : 0), input.parts[0]);
  try
    {
      std::vector<std::string> warnings;
      const Tissue t = input.choice == "txt" ? read_topospam_tissue(file, 1e-10, &warnings) : read_mesh_tissue(file, dual);
      (void)t.check_invariants();
    }
  catch (const std::runtime_error &)
    {
      // the documented way to reject a file
    }
  return 0;
}
