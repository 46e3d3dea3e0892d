#pragma once
// Checkpoints of a spring-lattice run, taken between two relaxer iterations
// (or at the end of the last stage): enough to continue the run exactly, i.e.
// the stage, the rest lengths of that stage (intrinsic viscosity remodels them
// between stages), the relaxer's state, the convergence history of earlier
// stages, the statistics rows and the frames written so far.
#include <topofem/spring_lattice/relaxer.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace topofem::spring_lattice
{
  struct LatticeCheckpoint
  {
    unsigned int                                 stage            = 0;
    unsigned int                                 total_iterations = 0; // of the earlier stages
    std::vector<double>                          rest_lengths;         // per spring
    std::vector<IterationRecord>                 history;              // earlier stages, global iteration numbers
    RelaxationState                              relaxation;
    std::vector<std::pair<double, std::string>> frames;               // relaxation.pvd
    std::string                                  statistics;           // Statistics::save()
  };

  // Writes the files into `directory` (each atomically); on the root process only.
  void
  write_checkpoint(const std::filesystem::path &directory, const LatticeCheckpoint &checkpoint);

  // std::runtime_error naming the file if anything is missing or malformed.
  LatticeCheckpoint
  read_checkpoint(const std::filesystem::path &directory);
} // namespace topofem::spring_lattice
