// `topofem` for the vertex model's scene tests. Identical to source/app/main.cc,
// except that in a partial developer build (TOPOFEM_LIBRARIES="core;vertex_model")
// the front end's default model name "Stokes" is not registered and deal.II
// rejects that default; a placeholder is registered under that name only when
// the real one is absent.

#include <deal.II/base/mpi.h>

#include <topofem/core/front_end.h>
#include <topofem/core/input_error.h>
#include <topofem/core/model.h>

namespace
{
  const bool placeholder = topofem::ModelRegistry::all().count("Stokes") ||
                           topofem::ModelRegistry::add(
                             "Stokes", "(not built in this partial build)",
                             [](unsigned int) -> std::unique_ptr<topofem::Model> {
                               throw topofem::InputError("Model", "the Stokes model is not built");
                             });
} // namespace

int
main(int argc, char **argv)
{
  (void)placeholder;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return topofem::run_front_end(argc, argv);
}
