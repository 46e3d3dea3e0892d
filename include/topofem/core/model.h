#pragma once
// A model is what `set Model = ...` chooses: it owns its parameters (declared in
// its own subsection), checks them before anything is written, then runs.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/registry.h>

#include <memory>

namespace topofem
{
  class RunContext;

  class Model
  {
  public:
    virtual ~Model() = default;

    // Reads and checks the model's parameters. Must throw InputError for every
    // problem it can detect (missing files included): nothing has been written yet.
    virtual void
    parse_parameters(dealii::ParameterHandler &prm) = 0;

    // Runs the model; the output directory exists and holds the parameters.
    virtual void
    run(RunContext &context) = 0;
  };

  // Models are created for a space dimension (2 or 3); a model that exists in one
  // dimension only throws InputError for the other.
  using ModelRegistry = Registry<Model, unsigned int>;
} // namespace topofem

// TOPOFEM_REGISTER_MODEL("name", "description", creator(dim), declare_parameters(prm))
#define TOPOFEM_REGISTER_MODEL(...) TOPOFEM_REGISTER(topofem::ModelRegistry, __VA_ARGS__)
