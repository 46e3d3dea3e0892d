#pragma once
// Field output of FE models (subsection "Output"): the scene lists the fields it
// wants; frames are VTU pieces with a PVTU record per frame (or XDMF + HDF5 for
// large parallel runs) indexed by a .pvd time series that names only complete files.
#include <deal.II/base/data_out_base.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/numerics/data_out.h>

#include <topofem/core/time_series.h>

#include <memory>
#include <set>
#include <string>

namespace topofem
{
  class RunContext;

  template <int dim>
  class FieldOutput
  {
  public:
    // available: the field names the model can write, with their meaning, for the documentation.
    static void
    declare_parameters(dealii::ParameterHandler &prm, const std::string &available, const std::string &defaults);

    // Reads subsection "Output"; throws InputError for a field not in `available` ("a|b|c").
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &available);

    bool
    wants(const std::string &field) const
    {
      return fields.count(field) > 0;
    }

    bool
    enabled() const
    {
      return format != "none" && !fields.empty();
    }

    // The number of the next frame (files a model writes next to it carry it).
    unsigned int
    frame_number() const
    {
      return frame;
    }

    // Writes one frame of `data_out` (patches already built) at `time`.
    void
    write(dealii::DataOut<dim> &data_out, double time, RunContext &context);

    // The frame counter and the .pvd entries written so far, and back: a run
    // restarted from a checkpoint continues the series (frames after the
    // checkpoint are overwritten). The hdf5 series restarts its .xdmf index.
    void
    save(std::ostream &out) const;
    void
    restore(std::istream &in, RunContext &context);

    unsigned int
    patch_subdivisions(unsigned int fe_degree) const
    {
      return subdivisions > 0 ? subdivisions : fe_degree;
    }

  private:
    std::set<std::string>                   fields;
    std::string                             format = "vtu";
    unsigned int                            subdivisions = 0;
    unsigned int                            frame = 0;
    std::unique_ptr<TimeSeriesIndex>        index;
    std::vector<dealii::XDMFEntry>          xdmf_entries;
  };
} // namespace topofem
