// libFuzzer target for the active fluid's initial-polarity file (PolarityFile, source/
// active_fluid/polarity_file.cc): meshfree point data (.csv, .vtp through compare's readers) and
// TopoFEM field output (.vtu, .pvd through compare::FemSnapshot), in 2D and 3D, then bound to a
// unit box and evaluated at its centre. "#2.csv", "#3.vtu", ... on the first line picks the
// dimension and format; for .pvd a second part is its frame "frame.vtu".
// Documented error: InputError (naming the entry "Initial polarity/File").
#include <deal.II/lac/vector.h>

#include <topofem/active_fluid/polarity_file.h>
#include <topofem/core/input_error.h>

#include "fuzz_reader.h"

namespace
{
  template <int dim>
  void
  read(const std::filesystem::path &file)
  {
    const topofem::PolarityFile<dim> polarity("Active fluid/Initial polarity/File", file.string(), "auto");
    (void)polarity.time();
    (void)polarity.description();
    dealii::Point<dim> lo, hi, centre;
    for (int d = 0; d < dim; ++d)
      hi[d] = 1, centre[d] = 0.5;
    std::array<bool, dim> periodic{};
    periodic[0]         = true;
    const auto function = polarity.bind(dealii::BoundingBox<dim>({lo, hi}), periodic);
    dealii::Vector<double> value(dim);
    function->vector_value(centre, value);
  }
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  static const std::vector<std::string> choices = {"2.csv", "3.csv", "2.vtp", "3.vtp", "2.vtu", "3.vtu", "2.pvd", "3.pvd"};
  const topofem::fuzz::Input input = topofem::fuzz::split_input(data, size, choices);
  const auto file = topofem::fuzz::write_file("polarity" + input.choice.substr(1), input.parts[0]);
  if (input.parts.size() > 1)
    topofem::fuzz::write_file("frame.vtu", input.parts[1]);
  try
    {
      if (input.choice[0] == '2')
        read<2>(file);
      else
        read<3>(file);
    }
  catch (const topofem::InputError &)
    {
      // the documented way to reject a file
    }
  return 0;
}
