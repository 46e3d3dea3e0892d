// libFuzzer target for the meshfree-comparison readers (source/compare/readers.cc) through
// read_meshfree: OpenFPM CSV, TopoSPAM vertex-model JSON, and VTK XML point sets (.vtp, .pvtp,
// .vtu, .pvtu; VTK parses the XML, ours is the wrapper: messages, points, polygons, fields and
// the time looked up in the XML text). "#csv" etc. on the first line picks the format (see
// fuzz_reader.h); for .pvtp/.pvtu a second part is the piece "piece.vtp"/"piece.vtu".
// Documented error: compare::DataError. Built with TOPOFEM_FUZZ_VTK=0 (csv, json only) as
// fuzz_meshfree_text and with TOPOFEM_FUZZ_VTK=1 (the VTK formats only) as fuzz_meshfree_vtk,
// so that the fast text formats get their share of the time.
#include <topofem/compare/readers.h>

#include "fuzz_reader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  using namespace topofem;
  static const std::vector<std::string> formats =
    TOPOFEM_FUZZ_VTK ? std::vector<std::string>{"vtp", "pvtp", "vtu", "pvtu"} : std::vector<std::string>{"csv", "json"};
  const fuzz::Input input = fuzz::split_input(data, size, formats);
  const auto        file  = fuzz::write_file("frame." + input.choice, input.parts[0]);
  if (input.parts.size() > 1)
    fuzz::write_file(input.choice == "pvtu" ? "piece.vtu" : "piece.vtp", input.parts[1]);
  try
    {
      const compare::ParticleData d = compare::read_meshfree(file);
      for (const auto &[name, f] : d.fields)
        if (f.n_components == 0 || f.values.size() != d.size() * f.n_components)
          __builtin_trap(); // a field that does not match the points
      for (const auto &cell : d.polygons)
        for (const unsigned int v : cell)
          if (v >= d.size())
            __builtin_trap(); // a polygon naming a vertex that does not exist
    }
  catch (const compare::DataError &)
    {
      // the documented way to reject a file
    }
  return 0;
}
