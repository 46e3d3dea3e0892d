#pragma once
// `set Model = vertex model`: the active vertex model on a sphere
// (physics.md §2). Parameters in the subsection "Vertex model"; run with
// `topofem --print-parameters "Vertex model"` for the full list.
//
// run(): builds the Dynamics for the initial tissue, then either integrates
// (explicit Euler, Dormand–Prince 5(4) or the linearly implicit Rosenbrock ROS2; noise and T1 transitions after each
// accepted step) writing a frame and a statistics row every frame interval, or
// relaxes the passive tissue by gradient descent (Run mode = relaxation).

#include <deal.II/base/function_parser.h>

#include <topofem/core/checkpoint.h>
#include <topofem/core/model.h>
#include <topofem/vertex_model/checkpoint.h>
#include <topofem/vertex_model/dynamics.h>
#include <topofem/vertex_model/t1.h>
#include <topofem/vertex_model/t2.h>
#include <topofem/vertex_model/relaxer.h>

#include <memory>
#include <optional>
#include <string>

namespace topofem::vertex_model
{
  class VertexModel : public Model
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm) override;
    void
    run(RunContext &context) override;

    enum class RunMode
    {
      dynamics,
      relaxation
    };
    enum class IntegratorKind
    {
      explicit_euler,
      dormand_prince,
      rosenbrock
    };
    enum class InitialPolarity
    {
      random,
      axisymmetric,
      expression
    };

    struct Parameters
    {
      RunMode              mode = RunMode::dynamics;
      MechanicalParameters mechanics;
      ActiveParameters     active;
      bool                 t1_enabled = true;
      T1Parameters         t1;
      bool                 t2_enabled = true;
      T2Parameters         t2;
      InitialPolarity      initial_polarity = InitialPolarity::random;
      Vec3                 axis{0, 0, 1};
      double               a0 = 0; // radians
      unsigned int         seed = 1;
      double               noise_off_time = -1;
      IntegratorKind       integrator     = IntegratorKind::explicit_euler;
      double               time_step = 0.2, end_time = 1, tolerance = 1e-6, dt_min = 1e-8, dt_max = 1;
      bool                 interpolate_frames = false; // adaptive: frames by dense output, steps not cut
      bool                 rotating_frame     = true;  // Rosenbrock: steps in the co-rotating frame
      RelaxationParameters relaxation;
      bool                 initial_relaxation = false; // relax passively before the dynamics
      double               frame_interval = 1;
      bool                 write_frames   = true;
      bool                 plots          = true;
      bool                 write_checkpoint = true; // checkpoint.txt at the end of a dynamics run
      CheckpointParameters checkpoint;              // periodic checkpoints, Resume
      ParameterFingerprint fingerprint;             // the entries a resumed run must not change
    };

    const Parameters &
    parameters() const
    {
      return params;
    }
    // The tissue built by parse_parameters (on the sphere of radius R, or scaled).
    const Tissue &
    initial_tissue() const
    {
      return tissue;
    }
    // Initial polarity of every cell, as chosen by the parameters.
    std::vector<Vec3>
    initial_polarity(const std::vector<Vec3> &x) const;

  private:
    void
    run_dynamics(RunContext &context);
    void
    run_relaxation(RunContext &context);

    Parameters                                 params;
    std::vector<std::string>                   input_warnings; // printed by run()
    std::optional<Checkpoint>                  restart;        // Source = checkpoint, or Checkpoint/Resume
    std::optional<std::filesystem::path>       resume_from;    // Checkpoint/Resume: its directory
    Tissue                                     tissue;
    std::unique_ptr<dealii::FunctionParser<3>> polarity_expression;
  };
} // namespace topofem::vertex_model
