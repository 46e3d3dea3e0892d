#pragma once
// `set Model = spring lattice`: shape programming of a thin or thick sheet by a
// pattern of spontaneous deformation (physics.md §3). The run:
//   build_lattice -> set_rest_lengths -> perturb -> relax (per stage) ->
//   curvatures -> output.
#include <topofem/core/checkpoint.h>
#include <topofem/core/model.h>
#include <topofem/spring_lattice/deformation.h>
#include <topofem/spring_lattice/lattice_source.h>
#include <topofem/spring_lattice/relaxer.h>

#include <memory>

namespace topofem
{
  class RunContext;
}

namespace topofem::spring_lattice
{
  class SpringLatticeModel : public Model
  {
  public:
    explicit SpringLatticeModel(unsigned int dimension);

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm) override;

    void
    run(RunContext &context) override;

    // The pieces of run(), public for tests that drive the model without files.
    Lattice
    build_lattice() const;

    std::vector<Vec3>
    initial_positions(const Lattice &lattice) const;

    struct Deformation
    {
      std::vector<NodeCoordinates>      coordinates;
      std::vector<Frame>                frames;
      std::vector<dealii::Tensor<2, 3>> lambda;
      std::vector<std::array<double, 3>> stretches;
    };
    // Frames and lambda at every node; sets the rest lengths unless the
    // lattice brings its own (TopoSPAM import with 'Use its rest lengths').
    Deformation
    apply_spontaneous_deformation(Lattice &lattice) const;

    const Relaxer &
    relaxer() const
    {
      return *relaxer_;
    }

    const StoppingRules &
    stopping_rules() const
    {
      return rules;
    }

    bool
    pins_rigid_modes() const
    {
      return pin_rigid_modes;
    }

  private:
    const unsigned int                  dimension;
    std::string                         shape;
    LatticeOptions                      options;
    std::unique_ptr<LatticeSource>      source;
    std::unique_ptr<DeformationPattern> pattern;
    Director                            director = Director::radial;
    std::map<std::string, double>       constants;
    std::vector<Expression>             director_field;
    std::unique_ptr<Expression>         normal_displacement;
    double                              random_amplitude = 0.;
    unsigned int                        random_seed      = 1;
    std::unique_ptr<Relaxer>            relaxer_;
    std::string                         relaxer_name;
    StoppingRules                       rules;
    bool                                pin_rigid_modes = true;
    double                              relaxation_time = 0., stage_time_step = 0., end_time = 0.;
    unsigned int                        frame_interval   = 0;
    bool                                convergence_plot = true;
    CheckpointParameters                checkpoint_parameters;
    ParameterFingerprint                fingerprint;
    std::optional<std::filesystem::path> resume_from;
    // Built and checked by parse_parameters (bad stretches are input errors).
    Lattice     lattice;
    Deformation deformation;
  };
} // namespace topofem::spring_lattice
