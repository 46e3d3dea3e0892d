#pragma once
// Checkpoints of a vertex-model run: junction positions, the connectivity of
// the Surface_mesh exactly as it is in memory (the halfedges' targets, next
// halfedges and cells, each junction's and cell's halfedge: the order of bonds
// and corners decides the order of the force sums, so a tissue rebuilt from its
// polygons would not continue bit for bit after T1 transitions), polarities,
// time, counters and the noise generator's state, in a text file written
// atomically with 17 significant digits. Periodic checkpoints
// (Vertex model/Checkpoint) also hold the time loop's bookkeeping (LoopState),
// so that a resumed run writes the statistics rows and frames of the
// uninterrupted run bit for bit (Rosenbrock: the factorisation in use is
// rebuilt from its saved positions and step, with the same numbers).
// Files of format 1 (cells as polygons) are still read.

#include <topofem/vertex_model/tissue.h>

#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace topofem::vertex_model
{
  // The time loop's state beyond time, step, dt and the T1 count.
  struct LoopState
  {
    double            last_dt = 0, next_frame = 0, last_frame_time = 0, max_torque_residual = 0;
    double            wall_seconds = 0, integration_seconds = 0, integration_cpu_seconds = 0;
    unsigned int      t2_total = 0, t1_since_frame = 0, frame = 0, rejected = 0, steps_at_minimum = 0;
    unsigned long     force_evaluations = 0;
    std::vector<Vec3> cell_velocity; // of the last force evaluation ('Traction direction = velocity')
    // Rosenbrock: the positions and step of the factorisation in use (none:
    // empty), and the number of factorisations (Rosenbrock::factorisation).
    std::vector<Vec3> factorised_positions;
    double            factorised_step = 0;
    unsigned long     factorisations  = 0;
  };

  struct CheckpointState
  {
    double                   time = 0, dt = 0;
    unsigned long            step     = 0;
    unsigned int             t1_total = 0;
    std::string              rng_state;
    std::optional<LoopState> loop; // periodic checkpoints only
  };

  struct Checkpoint
  {
    Tissue          tissue; // positions and polarity property map
    CheckpointState state;
  };

  // The mesh must hold no garbage (as between steps).
  void
  write_checkpoint(const std::filesystem::path &file, const Tissue &tissue, const CheckpointState &state);

  // Throws std::runtime_error with a located message on a malformed file.
  Checkpoint
  read_checkpoint(const std::filesystem::path &file);
} // namespace topofem::vertex_model
