#include <topofem/core/atomic_file.h>
#include <topofem/core/checkpoint.h>
#include <topofem/core/input_error.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace topofem
{
  void
  CheckpointParameters::declare_parameters(dealii::ParameterHandler &prm, const std::string &may_change)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry("Every steps", "0", dealii::Patterns::Integer(0),
                      "Write a checkpoint (output directory, checkpoint/) every N accepted steps; 0: never. "
                      "When checkpoints are enabled, one is also written at the end of the run.");
    prm.declare_entry("Every wall seconds", "0", dealii::Patterns::Double(0),
                      "Write a checkpoint when this much wall time has passed since the last one; 0: never.");
    prm.declare_entry("Resume", "false", dealii::Patterns::Selection("false|true|auto"),
                      "true: continue from the checkpoint in the output directory (an error if there is none "
                      "or if it was written with different parameters; only " + may_change + " may change); "
                      "auto: continue if there is one, else start from the initial state; false: start from "
                      "the initial state.");
    prm.leave_subsection();
  }

  void
  CheckpointParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    every_steps         = prm.get_integer("Every steps");
    every_seconds       = prm.get_double("Every wall seconds");
    const std::string r = prm.get("Resume");
    resume = r == "true" ? Resume::required : r == "auto" ? Resume::if_present : Resume::never;
    prm.leave_subsection();
  }

  bool
  CheckpointParameters::due(const unsigned long step, const double seconds_since_last, MPI_Comm communicator) const
  {
    const bool by_steps = every_steps > 0 && step % every_steps == 0;
    const bool by_wall =
      every_seconds > 0 && dealii::Utilities::MPI::max(seconds_since_last, communicator) >= every_seconds;
    return by_steps || by_wall;
  }

  ParameterFingerprint
  parameter_fingerprint(const dealii::ParameterHandler &prm,
                        const std::vector<std::string> &prefixes,
                        const std::vector<std::string> &ignored)
  {
    // Walk the short PRM print: "subsection X", "end", "set A = B".
    std::ostringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::ShortPRM);
    std::istringstream       in(text.str());
    std::vector<std::string> path;
    ParameterFingerprint     result;
    auto                     below = [](const std::string &entry, const std::string &prefix) {
      return prefix.back() == '/' ? entry.rfind(prefix, 0) == 0 : entry == prefix;
    };
    for (std::string line; std::getline(in, line);)
      {
        line.erase(0, line.find_first_not_of(" \t"));
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(line.substr(11));
        else if (line == "end" && !path.empty())
          path.pop_back();
        else if (line.rfind("set ", 0) == 0)
          {
            const auto  equals = line.find(" = ");
            std::string entry  = equals == std::string::npos ? line.substr(4) : line.substr(4, equals - 4);
            std::string value  = equals == std::string::npos ? "" : line.substr(equals + 3);
            entry.erase(entry.find_last_not_of(" ") + 1);
            std::string full;
            for (const std::string &s : path)
              full += s + "/";
            full += entry;
            bool keep = false;
            for (const std::string &p : prefixes)
              keep = keep || below(full, p);
            for (const std::string &p : ignored)
              keep = keep && !below(full, p);
            if (keep)
              result[full] = value;
          }
      }
    return result;
  }

  void
  write_fingerprint(const std::filesystem::path &file, const ParameterFingerprint &fingerprint)
  {
    write_file_atomically(file, [&](std::ostream &out) {
      for (const auto &[entry, value] : fingerprint)
        out << entry << '\t' << value << '\n';
    });
  }

  ParameterFingerprint
  read_fingerprint(const std::filesystem::path &file)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot read " + file.string());
    ParameterFingerprint result;
    for (std::string line; std::getline(in, line);)
      {
        const auto tab = line.find('\t');
        if (tab != std::string::npos)
          result[line.substr(0, tab)] = line.substr(tab + 1);
      }
    return result;
  }

  std::string
  fingerprint_differences(const ParameterFingerprint &checkpoint, const ParameterFingerprint &scene)
  {
    std::string differences;
    auto        value = [](const ParameterFingerprint &f, const std::string &entry) {
      const auto it = f.find(entry);
      return it == f.end() ? std::string("(not set)") : "'" + it->second + "'";
    };
    ParameterFingerprint all = checkpoint;
    all.insert(scene.begin(), scene.end());
    for (const auto &[entry, unused] : all)
      if (value(checkpoint, entry) != value(scene, entry))
        differences += "  " + entry + ": checkpoint " + value(checkpoint, entry) + ", scene " + value(scene, entry) + "\n";
    return differences;
  }

  namespace checkpoint
  {
    namespace
    {
      const char *const link_name = "checkpoint", *const complete_marker = "complete";
    }

    std::optional<std::filesystem::path>
    latest(const std::filesystem::path &output_directory)
    {
      const std::filesystem::path link = output_directory / link_name;
      std::error_code             error;
      if (!std::filesystem::is_symlink(link, error))
        return std::nullopt;
      const std::filesystem::path target = output_directory / std::filesystem::read_symlink(link, error);
      if (error || !std::filesystem::is_regular_file(target / complete_marker))
        return std::nullopt;
      return target;
    }

    std::filesystem::path
    begin(const std::filesystem::path &output_directory, const unsigned long step, MPI_Comm communicator)
    {
      // The published checkpoint is never rewritten in place: a run that
      // starts anew (Resume = false) and reaches the step of the published
      // one writes under the alternative name.
      std::filesystem::path directory = output_directory / ("checkpoint-" + std::to_string(step));
      std::error_code       error;
      if (const auto published = latest(output_directory);
          published && std::filesystem::equivalent(*published, directory, error))
        directory += "-b";
      if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
        {
          std::filesystem::remove_all(directory); // a partial leftover of a killed run
          std::filesystem::create_directories(directory);
        }
      MPI_Barrier(communicator);
      return directory;
    }

    void
    commit(const std::filesystem::path &output_directory, const std::filesystem::path &directory,
           MPI_Comm communicator)
    {
      MPI_Barrier(communicator); // every process has written its part
      if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
        {
          write_file_atomically(directory / complete_marker, [](std::ostream &out) { out << "complete\n"; });
          const std::filesystem::path link      = output_directory / link_name;
          const std::filesystem::path temporary = output_directory / ".checkpoint.link.tmp";
          std::filesystem::remove(temporary);
          std::filesystem::create_directory_symlink(directory.filename(), temporary);
          commit_file(temporary, link); // rename(2): atomic, also over the old link
          for (const auto &entry : std::filesystem::directory_iterator(output_directory))
            if (entry.is_directory() && !entry.is_symlink() && entry.path().filename() != directory.filename() &&
                entry.path().filename().string().rfind("checkpoint-", 0) == 0)
              std::filesystem::remove_all(entry.path());
        }
      MPI_Barrier(communicator);
    }

    std::filesystem::path
    write(const std::filesystem::path &output_directory, const unsigned long step, MPI_Comm communicator,
          const std::function<void(const std::filesystem::path &directory)> &write_files)
    {
      const std::filesystem::path directory = begin(output_directory, step, communicator);
      std::string                 failure;
      try
        {
          write_files(directory);
        }
      catch (const std::exception &e)
        {
          failure = e.what();
        }
      if (dealii::Utilities::MPI::max(failure.empty() ? 0 : 1, communicator) == 0)
        {
          commit(output_directory, directory, communicator);
          return directory;
        }
      std::error_code error;
      if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
        std::filesystem::remove_all(directory, error); // never published: no reader can miss it
      MPI_Barrier(communicator);
      const auto kept = latest(output_directory);
      throw std::runtime_error(
        "writing the checkpoint of step " + std::to_string(step) + " into '" + directory.string() + "' failed: " +
        (failure.empty() ? "another process could not write its part" : failure) +
        ". Nothing of it is published: " +
        (kept ? "the last complete checkpoint '" + kept->string() + "' stays, and Resume = auto continues from it" :
                "there is no earlier complete checkpoint"));
    }

    void
    verify_triangulation_data(const std::filesystem::path &base, const unsigned long long n_global_active_cells)
    {
      // <base>.info: a line of names, then "version nproc n_fixed n_variable n_coarse_cells".
      const std::filesystem::path info = base.string() + ".info", data = base.string() + "_fixed.data";
      std::ifstream               in(info);
      std::string                 names;
      unsigned int                version = 0, processes = 0, n_fixed = 0;
      if (!std::getline(in, names) || !(in >> version >> processes >> n_fixed))
        throw std::runtime_error("'" + info.string() + "' is unreadable or truncated");
      if (n_fixed == 0)
        return;
      // The header of the fixed-size data: n_fixed + 1 cumulative sizes per
      // cell (the cell status first); the cells' data follow.
      std::ifstream             fixed(data, std::ios::binary);
      std::vector<unsigned int> cumulative(n_fixed + 1);
      fixed.read(reinterpret_cast<char *>(cumulative.data()), cumulative.size() * sizeof(unsigned int));
      std::error_code          error;
      const unsigned long long actual   = std::filesystem::file_size(data, error);
      const unsigned long long expected = cumulative.size() * sizeof(unsigned int) +
                                          n_global_active_cells * static_cast<unsigned long long>(cumulative.back());
      if (!fixed || error || actual != expected)
        throw std::runtime_error("'" + data.string() + "' holds " + (error ? std::string("no") : std::to_string(actual)) +
                                 " bytes, " + (fixed ? std::to_string(expected) : std::string("a header and the data")) +
                                 " expected for " + std::to_string(n_global_active_cells) +
                                 " cells: it is truncated (the disk is full, a quota or file size limit is "
                                 "reached, or the directory is not writable)");
    }

    std::optional<std::filesystem::path>
    resume_point(const std::filesystem::path &output_directory, const CheckpointParameters::Resume resume,
                 const ParameterFingerprint &fingerprint, const std::string &entry, const std::string &may_change)
    {
      if (resume == CheckpointParameters::Resume::never)
        return std::nullopt;
      const auto found = latest(output_directory);
      if (!found && resume == CheckpointParameters::Resume::required)
        throw InputError(entry, "true, but the output directory '" + output_directory.string() +
                                  "' holds no complete checkpoint (checkpoint/ and its 'complete' mark); "
                                  "use 'auto' to start from the initial state when there is none");
      if (found)
        {
          const std::string differences = fingerprint_differences(read_fingerprint(*found / "parameters.txt"), fingerprint);
          if (!differences.empty())
            throw InputError(entry, "the checkpoint " + found->string() + " was written with other parameters:\n" +
                                      differences + "A restart may change only " + may_change +
                                      "; set Resume = false to start anew");
        }
      return found;
    }
  } // namespace checkpoint
} // namespace topofem
