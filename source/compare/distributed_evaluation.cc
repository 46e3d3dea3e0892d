#include <topofem/compare/distributed_evaluation.h>
#include <topofem/compare/particle_data.h>

#include "internal.h"

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>

#include <limits>

namespace topofem::compare
{
  template <int dim>
  DistributedFemEvaluation<dim>::DistributedFemEvaluation(MPI_Comm                     communicator,
                                                          const std::filesystem::path &file,
                                                          const std::optional<double>  time,
                                                          const double                 time_tolerance,
                                                          const std::array<bool, dim>  periodic)
    : communicator(communicator)
  {
    namespace MPI           = dealii::Utilities::MPI;
    const unsigned int rank = MPI::this_mpi_process(communicator), size = MPI::n_mpi_processes(communicator);
    // A problem on one process stops all of them (none may be left waiting).
    std::string error;
    try
      {
        snapshot = std::make_unique<FemSnapshot<dim>>(file, time, time_tolerance,
                                                      typename FemSnapshot<dim>::Share{rank, size});
      }
    catch (const DataError &e)
      {
        error = e.what();
      }
    const unsigned int failed = MPI::min(error.empty() ? size : rank, communicator);
    if (failed < size)
      {
        // Every process reports the lowest failing process's message.
        throw DataError(MPI::broadcast(communicator, error, failed));
      }

    const FemSnapshot<dim> &local = *snapshot;
    const bool              holds = local.n_patches() > 0;
    total_patches                 = MPI::sum(local.n_patches(), communicator);
    if (total_patches == 0)
      throw DataError(local.file().string() + ": not a readable VTK unstructured grid with cells");
    frame_degree = MPI::max(holds ? local.degree() : 0u, communicator);

    // The time: the same in every piece that has it.
    const double none = -std::numeric_limits<double>::max();
    const double t    = MPI::max(local.time() ? *local.time() : none, communicator);
    if (t != none)
      frame_time = t;

    // The whole frame's box, for the periodic wrap.
    dealii::Point<dim> lo, hi;
    for (int d = 0; d < dim; ++d)
      {
        lo[d] = MPI::min(holds ? local.bounding_box().lower_bound(d) : -none, communicator);
        hi[d] = MPI::max(holds ? local.bounding_box().upper_bound(d) : none, communicator);
      }
    snapshot->set_domain_box(dealii::BoundingBox<dim>(std::make_pair(lo, hi)));
    snapshot->set_periodic(periodic);

    // Field names and components: the union of what the holding processes have.
    std::map<std::string, unsigned int> held;
    if (holds)
      for (const auto &[name, f] : local.fields())
        held[name] = f.n_components;
    for (const auto &part : MPI::all_gather(communicator, held))
      components.insert(part.begin(), part.end());
  }

  template <int dim>
  unsigned int
  DistributedFemEvaluation<dim>::n_components(const std::string &field) const
  {
    const auto it = components.find(field);
    if (it == components.end())
      throw internal::missing_fem_field(file(), field, components);
    return it->second;
  }

  template <int dim>
  typename DistributedFemEvaluation<dim>::Values
  DistributedFemEvaluation<dim>::evaluate(const std::vector<dealii::Point<dim>> &points,
                                          const std::vector<std::string>        &fields) const
  {
    const std::size_t n    = points.size();
    const int         rank = dealii::Utilities::MPI::this_mpi_process(communicator);
    std::vector<std::optional<typename FemSnapshot<dim>::Location>> where(n);

    // Who evaluates each point: the least `outside`, then the lowest rank.
    struct Claim
    {
      double outside;
      int    rank;
    };
    std::vector<Claim> claims(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        where[i]  = snapshot->n_patches() > 0 ? snapshot->locate(points[i]) : std::nullopt;
        claims[i] = {where[i] ? where[i]->outside : std::numeric_limits<double>::max(), rank};
      }
    MPI_Allreduce(MPI_IN_PLACE, claims.data(), n, MPI_DOUBLE_INT, MPI_MINLOC, communicator);

    Values result;
    result.found.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      result.found[i] = claims[i].outside != std::numeric_limits<double>::max();
    for (const auto &name : fields)
      {
        const unsigned int   c = n_components(name);
        std::vector<double> &v = result.values[name];
        v.assign(n * c, 0.0);
        for (std::size_t i = 0; i < n; ++i)
          if (result.found[i] && claims[i].rank == rank)
            {
              const auto value = snapshot->value(*where[i], name);
              std::copy(value.begin(), value.end(), v.begin() + i * c);
            }
        MPI_Allreduce(MPI_IN_PLACE, v.data(), v.size(), MPI_DOUBLE, MPI_SUM, communicator);
      }
    return result;
  }

  template class DistributedFemEvaluation<2>;
  template class DistributedFemEvaluation<3>;
} // namespace topofem::compare
