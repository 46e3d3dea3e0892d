#pragma once
// Generic parts of checkpoint/restart, for any model:
// - CheckpointParameters: subsection "Checkpoint" (every N steps, every T wall
//   seconds, Resume = false|true|auto);
// - checkpoint directories: each checkpoint is written into its own
//   directory <output>/checkpoint-<step>/ and, once complete, published by
//   atomically renaming a symbolic link <output>/checkpoint onto it, so that a
//   run killed at any moment leaves the last complete checkpoint in place;
// - a parameter fingerprint: the scene's entries that a restart must not
//   change, stored with the checkpoint and compared on resume.
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace topofem
{
  struct CheckpointParameters
  {
    enum class Resume
    {
      never,     // false: start from the initial state (an old checkpoint is overwritten)
      required,  // true: continue from the checkpoint; an error if there is none
      if_present // auto: continue if there is a checkpoint, else start
    };

    unsigned int every_steps   = 0; // 0: never
    double       every_seconds = 0; // wall time; 0: never
    Resume       resume        = Resume::never;

    bool
    enabled() const
    {
      return every_steps > 0 || every_seconds > 0;
    }

    // Whether a checkpoint is due after `step` (counted by the model), with
    // `seconds_since_last` of wall time since the last one. The wall-time
    // criterion is decided collectively (the processes' clocks differ), so
    // every process of `communicator` must call this.
    bool
    due(unsigned long step, double seconds_since_last, MPI_Comm communicator) const;

    // Declares subsection "Checkpoint" in the current subsection;
    // `may_change` says which entries a restart may change (for the documentation).
    static void
    declare_parameters(dealii::ParameterHandler &prm, const std::string &may_change);
    // Enters subsection "Checkpoint" of the current subsection.
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  // The entries of a scene (path "A/B/entry" -> value) below the given
  // prefixes, except those below the ignored prefixes. A prefix ending in '/'
  // names a subsection, otherwise one entry.
  using ParameterFingerprint = std::map<std::string, std::string>;

  ParameterFingerprint
  parameter_fingerprint(const dealii::ParameterHandler &prm,
                        const std::vector<std::string> &prefixes,
                        const std::vector<std::string> &ignored);

  void
  write_fingerprint(const std::filesystem::path &file, const ParameterFingerprint &fingerprint);

  ParameterFingerprint
  read_fingerprint(const std::filesystem::path &file);

  // "" if equal; otherwise one line per differing entry:
  // "  Entry/path: checkpoint 'a', scene 'b'".
  std::string
  fingerprint_differences(const ParameterFingerprint &checkpoint, const ParameterFingerprint &scene);

  namespace checkpoint
  {
    // The complete checkpoint of an output directory, if any.
    std::optional<std::filesystem::path>
    latest(const std::filesystem::path &output_directory);

    // Creates (empty) the directory for the checkpoint of `step`; collective.
    std::filesystem::path
    begin(const std::filesystem::path &output_directory, unsigned long step, MPI_Comm communicator);

    // Marks `directory` complete, publishes it as <output>/checkpoint and
    // removes older checkpoint directories; collective.
    void
    commit(const std::filesystem::path &output_directory, const std::filesystem::path &directory,
           MPI_Comm communicator);

    // Writes the checkpoint of `step`: begin(), write_files(directory) on every
    // process, commit(). If write_files throws on any process, nothing is
    // published: the incomplete directory is removed, the last complete
    // checkpoint stays, and a std::runtime_error names the checkpoint, the
    // cause and the checkpoint kept; collective.
    std::filesystem::path
    write(const std::filesystem::path &output_directory, unsigned long step, MPI_Comm communicator,
          const std::function<void(const std::filesystem::path &directory)> &write_files);

    // deal.II writes the data attached to a distributed triangulation
    // (<base>_fixed.data) with MPI-IO and does not notice a short write (a full
    // disk, a file-size limit). Throws std::runtime_error naming the file unless
    // its size is the one that its header and <base>.info announce for
    // `n_global_active_cells` cells. Call after Triangulation::save, and after
    // Triangulation::load before anything is deserialized.
    void
    verify_triangulation_data(const std::filesystem::path &base, unsigned long long n_global_active_cells);

    // The checkpoint a run continues from: none for Resume = false, else the
    // latest complete one of `output_directory`. InputError naming `entry` (the
    // Resume entry) if Resume = true finds none, or if the checkpoint was written
    // with other parameters than `fingerprint`; `may_change` ("the end time, ...")
    // says in that message what a restart may change.
    std::optional<std::filesystem::path>
    resume_point(const std::filesystem::path &output_directory, CheckpointParameters::Resume resume,
                 const ParameterFingerprint &fingerprint, const std::string &entry, const std::string &may_change);
  } // namespace checkpoint
} // namespace topofem
