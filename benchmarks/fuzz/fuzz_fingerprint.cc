// libFuzzer target for the core checkpoint's parameter fingerprint (read_fingerprint, source/
// core/checkpoint.cc: a checkpoint's parameters.txt, "entry<TAB>value" lines) and its comparison
// with a scene's (fingerprint_differences). Documented error: std::runtime_error.
#include <topofem/core/checkpoint.h>

#include "fuzz_reader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const topofem::fuzz::Input input = topofem::fuzz::split_input(data, size, {});
  const auto file = topofem::fuzz::write_file("parameters.txt", input.parts[0]);
  try
    {
      const topofem::ParameterFingerprint f = topofem::read_fingerprint(file);
      if (!topofem::fingerprint_differences(f, f).empty())
        __builtin_trap(); // a fingerprint differs from itself
      (void)topofem::fingerprint_differences(f, {{"Model", "Stokes"}, {"Stokes/Viscosity", "1"}});
    }
  catch (const std::runtime_error &)
    {
      // the documented way to reject a file
    }
  return 0;
}
