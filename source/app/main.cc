#include <deal.II/base/mpi.h>

#include <topofem/core/front_end.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return topofem::run_front_end(argc, argv);
}
