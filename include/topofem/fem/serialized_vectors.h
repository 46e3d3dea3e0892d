#pragma once
// FE vectors saved with a distributed triangulation for a checkpoint, and read
// back after it is loaded: deal.II's SolutionTransfer serialization, which
// needs ghosted vectors that stay alive until Triangulation::save(). Shared
// by the models' checkpoints (the vectors are restored cell by cell, so the
// values are exactly the saved ones whatever the DoF numbering of the loaded
// mesh).
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_handler.h>

#include <vector>

namespace topofem
{
  template <int dim, typename VectorType>
  class SerializedVectors
  {
  public:
    explicit SerializedVectors(const dealii::DoFHandler<dim> &dof_handler)
      : transfer(dof_handler)
    {}

    // Attaches `vectors` (in this order) to the triangulation's next save(); once.
    // Owned vectors are copied into ghosted ones made by `ghosted_like()`
    // (e.g. a vector with the locally relevant ghosts); ghosted ones are used
    // as they are (they must live until the save).
    template <typename MakeGhosted>
    void
    prepare(const std::vector<const VectorType *> &vectors, const MakeGhosted &ghosted_like)
    {
      copies.reserve(vectors.size());
      std::vector<const VectorType *> attached;
      for (const VectorType *x : vectors)
        if (x->has_ghost_elements())
          attached.push_back(x);
        else
          {
            copies.push_back(ghosted_like());
            copies.back() = *x;
            attached.push_back(&copies.back());
          }
      transfer.prepare_for_serialization(attached);
    }

    // After Triangulation::load() and the DoFs distributed: the vectors saved,
    // in the order of prepare(), into owned vectors (already sized).
    void
    load(std::vector<VectorType *> vectors)
    {
      transfer.deserialize(vectors);
    }

  private:
    dealii::parallel::distributed::SolutionTransfer<dim, VectorType> transfer;
    std::vector<VectorType>                                            copies; // reserved: no reallocation
  };
} // namespace topofem
