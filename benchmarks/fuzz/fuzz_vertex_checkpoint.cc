// libFuzzer target for the vertex model's checkpoint reader (read_checkpoint, source/
// vertex_model/checkpoint.cc: checkpoint.txt). Documented error: std::runtime_error.
#include <topofem/vertex_model/checkpoint.h>

#include "fuzz_reader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const topofem::fuzz::Input input = topofem::fuzz::split_input(data, size, {});
  const auto file = topofem::fuzz::write_file("checkpoint.txt", input.parts[0]);
  try
    {
      const topofem::vertex_model::Checkpoint c = topofem::vertex_model::read_checkpoint(file);
      (void)c.tissue.check_invariants();
    }
  catch (const std::runtime_error &)
    {
      // the documented way to reject a file
    }
  return 0;
}
