#pragma once
// Disclination lines of a 3D nematic, found topologically. A 3D nematic line defect has no sign:
// carried around a loop that links it, the director comes back reversed (the Z2 holonomy of a
// line field), and around any other loop it comes back unchanged. Each cell face is such a
// loop through its four vertices: the director there (the eigenvector of Q's largest
// eigenvalue) is carried from vertex to vertex with the sign that keeps it closest, and the face
// is pierced when it returns reversed. The piercing points (face centres, O(h) from the line)
// trace the lines.
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace topofem
{
  struct Disclinations
  {
    // The pierced faces' centres, each face once (a face between two cells of the same level is
    // evaluated from the cell with the smaller id, a hanging face from its fine side), sorted
    // lexicographically.
    std::vector<dealii::Point<3>> piercings;
    // Connected lines: two pierced faces of one cell belong to the same line (a line enters and
    // leaves a cell through two of its faces), and so do the two sides of a periodic face.
    unsigned int lines = 0;
  };

  // On every process; q ghosted.
  Disclinations
  find_disclinations(const dealii::DoFHandler<3> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &q,
                     MPI_Comm communicator);
} // namespace topofem
