#pragma once
// Point evaluation of a TopoFEM frame distributed over the processes of a
// communicator. Each process reads and holds only its share of the frame (its
// pieces of a .pvtu; FemSnapshot::Share) and locates every requested point
// among its own patches; the process on which the point lies least outside a
// patch (the lowest rank on a tie) contributes its values. No process holds the
// whole mesh; every process gets every value. Periodic wraps use the box of the
// whole frame, so points beyond a periodic boundary find the patch of another
// process as well as of their own.
#include <deal.II/base/mpi.h>

#include <topofem/compare/fem_snapshot.h>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace topofem::compare
{
  template <int dim>
  class DistributedFemEvaluation
  {
  public:
    // Collective. Reads this process's share of `file` (as FemSnapshot does);
    // a DataError on every process if any could not read its share.
    DistributedFemEvaluation(MPI_Comm                     communicator,
                             const std::filesystem::path &file,
                             std::optional<double>        time           = std::nullopt,
                             double                       time_tolerance = 1e-6,
                             std::array<bool, dim>        periodic       = {});

    // The frame read and its time; totals over all processes.
    const std::filesystem::path &
    file() const
    {
      return snapshot->file();
    }
    std::optional<double>
    time() const
    {
      return frame_time;
    }
    std::size_t
    n_patches() const
    {
      return total_patches;
    }
    unsigned int
    degree() const
    {
      return frame_degree;
    }
    // The part this process holds.
    const FemSnapshot<dim> &
    local() const
    {
      return *snapshot;
    }

    // The number of components of a point field; a DataError naming the
    // fields the frame has if it has no such field.
    unsigned int
    n_components(const std::string &field) const;

    // Collective: every process passes the same points and fields.
    struct Values
    {
      std::vector<char>                          found;  // 1 if the point lies in the mesh
      std::map<std::string, std::vector<double>> values; // point-major, all components; 0 where not found
    };
    Values
    evaluate(const std::vector<dealii::Point<dim>> &points, const std::vector<std::string> &fields) const;

  private:
    MPI_Comm                          communicator;
    std::unique_ptr<FemSnapshot<dim>> snapshot;
    std::optional<double>             frame_time;
    std::size_t                       total_patches = 0;
    unsigned int                      frame_degree  = 1;
    std::map<std::string, unsigned int> components; // of the whole frame
  };
} // namespace topofem::compare
