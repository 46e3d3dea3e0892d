#pragma once
// What a running model gets from the core: the MPI communicator, the output
// directory, a log that rank 0 writes to the terminal and to log.txt, and the
// statistics table.
#include <deal.II/base/mpi.h>

#include <topofem/core/statistics.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

namespace topofem
{
  class RunContext
  {
  public:
    RunContext(MPI_Comm communicator, const std::filesystem::path &output_directory);
    ~RunContext();

    MPI_Comm
    communicator() const
    {
      return mpi_communicator;
    }

    bool
    is_root() const
    {
      return dealii::Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
    }

    const std::filesystem::path &
    output_directory() const
    {
      return directory;
    }

    // A path inside the output directory (sub-directories are created).
    std::filesystem::path
    output_path(const std::string &relative) const;

    // Rank 0: terminal and log.txt; other ranks: discarded.
    std::ostream &
    log()
    {
      return *log_stream;
    }

    Statistics &
    statistics()
    {
      return stats;
    }

    // Tells the user which file to open first; printed in the closing summary.
    void
    set_main_result(const std::string &relative_path)
    {
      main_result = relative_path;
    }

    const std::string &
    get_main_result() const
    {
      return main_result;
    }

  private:
    MPI_Comm                      mpi_communicator;
    std::filesystem::path         directory;
    std::ofstream                 log_file;
    std::unique_ptr<std::streambuf> tee_buffer;
    std::unique_ptr<std::ostream> log_stream;
    Statistics                    stats;
    std::string                   main_result;
  };
} // namespace topofem
