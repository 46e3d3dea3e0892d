#include <deal.II/base/mpi.h>

#include <topofem/core/front_end.h>

#include <cstdlib>

int
main(int argc, char **argv)
{
  // Open MPI's 'sm' shared-file-pointer component locks a named semaphore
  // (/dev/shm/sem.OMPIO_<file name>) while MPI_File_open runs; a process killed
  // there leaves it locked, and every later checkpoint save on the machine
  // (p4est opens '<checkpoint>/mesh') hangs. No shared file pointers are used,
  // so the component is left out (a user's own setting wins).
  setenv("OMPI_MCA_sharedfp", "^sm", 0);
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return topofem::run_front_end(argc, argv);
}
