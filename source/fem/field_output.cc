#include <topofem/core/input_error.h>
#include <topofem/core/run_context.h>
#include <topofem/fem/expression.h>
#include <topofem/fem/field_output.h>

#include <iomanip>
#include <sstream>

namespace topofem
{
  using namespace dealii;

  template <int dim>
  void
  FieldOutput<dim>::declare_parameters(ParameterHandler &prm, const std::string &available,
                                       const std::string &defaults)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Fields", defaults, Patterns::Anything(),
                      "Comma-separated fields written in each frame; only these are computed. "
                      "Available: " + available + ".");
    prm.declare_entry("Format", "vtu", Patterns::Selection("vtu|hdf5|none"),
                      "'vtu': one .vtu per process and a .pvtu per frame, indexed by "
                      "solution.pvd; 'hdf5': one .h5 per frame indexed by solution.xdmf "
                      "(large parallel runs); 'none': no field output.");
    prm.declare_entry("Subdivisions", "0", Patterns::Integer(0, 8),
                      "Each cell is written as this many sub-cells per direction (0: the FE degree), "
                      "so higher-order fields and curved cells show in ParaView.");
    prm.leave_subsection();
  }

  template <int dim>
  void
  FieldOutput<dim>::parse_parameters(ParameterHandler &prm, const std::string &available)
  {
    prm.enter_subsection("Output");
    const std::vector<std::string> allowed = split_list(available, '|');
    fields.clear();
    for (const std::string &f : split_list(prm.get("Fields"), ','))
      {
        if (std::find(allowed.begin(), allowed.end(), f) == allowed.end())
          throw InputError("Output/Fields", "unknown field '" + f + "'; available: " + available);
        fields.insert(f);
      }
    format       = prm.get("Format");
    subdivisions = prm.get_integer("Subdivisions");
    prm.leave_subsection();
  }

  template <int dim>
  void
  FieldOutput<dim>::write(DataOut<dim> &data_out, const double time, RunContext &context)
  {
    const MPI_Comm comm = context.communicator();
    std::ostringstream name;
    name << "solution-" << std::setw(5) << std::setfill('0') << frame;
    // A failed write (disk full, quota, permissions) names the frame; the frames before it stay
    // complete and indexed (the index is rewritten, atomically, only after a frame's files).
    auto write_files = [&]() {
      if (format == "vtu")
        {
          if (!index)
            {
              context.output_path("solution/x");
              index = std::make_unique<TimeSeriesIndex>(context.output_directory() / "solution.pvd");
            }
          MPI_Barrier(comm);
          DataOutBase::VtkFlags flags;
          flags.time                     = time;
          flags.cycle                    = frame;
          flags.write_higher_order_cells = false;
          data_out.set_flags(flags);
          // Every process's piece is complete before the index names the frame.
          std::string record, failure;
          try
            {
              record = data_out.write_vtu_with_pvtu_record(
                (context.output_directory() / "solution").string() + "/", "solution", frame, comm, 5, 0);
            }
          catch (const std::exception &e)
            {
              failure = e.what();
            }
          if (Utilities::MPI::max(failure.empty() ? 0 : 1, comm) > 0)
            throw std::runtime_error(failure.empty() ? "another process could not write its piece" : failure);
          if (context.is_root())
            index->add_frame(time, "solution/" + record);
          context.set_main_result("solution.pvd");
        }
      else if (format == "hdf5")
        {
          context.output_path("solution/x");
          MPI_Barrier(comm);
          DataOutBase::DataOutFilterFlags filter_flags(true, true);
          DataOutBase::DataOutFilter      filter(filter_flags);
          data_out.write_filtered_data(filter);
          const std::string h5 = "solution/" + name.str() + ".h5";
          data_out.write_hdf5_parallel(filter, (context.output_directory() / h5).string(), comm);
          xdmf_entries.push_back(data_out.create_xdmf_entry(filter, h5, time, comm));
          data_out.write_xdmf_file(xdmf_entries, (context.output_directory() / "solution.xdmf").string(), comm);
          context.set_main_result("solution.xdmf");
        }
    };
    try
      {
        write_files();
      }
    catch (const std::exception &e)
      {
        const std::string what = e.what();
        const bool        io   = what.find("input/output error") != std::string::npos;
        throw std::runtime_error("writing output frame " + std::to_string(frame) + " (t = " + std::to_string(time) +
                                 ") into '" + (context.output_directory() / "solution").string() + "' failed" +
                                 (io ? " with an input/output error: the disk is full, a quota or file size "
                                       "limit is reached, or the directory is not writable"
                                     : ": " + what) +
                                 ". The frames before it are complete and indexed.");
      }
    ++frame;
  }

  template <int dim>
  void
  FieldOutput<dim>::save(std::ostream &out) const
  {
    const auto &frames = index ? index->frames() : std::vector<std::pair<double, std::string>>();
    out << frame << ' ' << frames.size() << '\n' << std::setprecision(17);
    for (const auto &[t, file] : frames)
      out << t << ' ' << file << '\n';
  }

  template <int dim>
  void
  FieldOutput<dim>::restore(std::istream &in, RunContext &context)
  {
    std::size_t n_frames = 0;
    in >> frame >> n_frames;
    std::vector<std::pair<double, std::string>> frames(n_frames);
    for (auto &[t, file] : frames)
      in >> t >> file;
    if (!in)
      throw std::runtime_error("the field-output index of the checkpoint is unreadable");
    if (format == "vtu" && !frames.empty())
      {
        index = std::make_unique<TimeSeriesIndex>(context.output_directory() / "solution.pvd");
        if (context.is_root())
          index->restore(frames);
        context.set_main_result("solution.pvd");
      }
  }

  template class FieldOutput<2>;
  template class FieldOutput<3>;
} // namespace topofem
