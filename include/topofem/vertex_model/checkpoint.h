#pragma once
// Checkpoints of a vertex-model run: junction positions, cells (junction
// indices, counter-clockwise), polarities, time, counters and the noise
// generator's state, in a text file written atomically with 17 significant
// digits, so that a restart continues the run bit for bit (explicit Euler;
// the adaptive integrator restarts with the saved step proposal).

#include <topofem/vertex_model/tissue.h>

#include <filesystem>
#include <random>
#include <string>

namespace topofem::vertex_model
{
  struct Checkpoint
  {
    Tissue          tissue; // positions and polarity property map
    double          time = 0, dt = 0;
    unsigned long   step = 0;
    unsigned int    t1_total = 0;
    std::string     rng_state;
  };

  void
  write_checkpoint(const std::filesystem::path &file, const Tissue &tissue, double time, double dt,
                   unsigned long step, unsigned int t1_total, const std::mt19937_64 &rng);

  // Throws std::runtime_error with a located message on a malformed file.
  Checkpoint
  read_checkpoint(const std::filesystem::path &file);
} // namespace topofem::vertex_model
