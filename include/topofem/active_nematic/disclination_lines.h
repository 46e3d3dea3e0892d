#pragma once
// Disclination lines of a 3D nematic, found topologically. A 3D nematic line defect has no sign:
// carried around a loop that links it, the director comes back reversed (the Z2 holonomy of a
// line field), and around any other loop it comes back unchanged. Each cell face is such a
// loop through its four vertices: the director there (the eigenvector of Q's largest
// eigenvalue) is carried from vertex to vertex with the sign that keeps it closest, and the face
// is pierced when it returns reversed. The piercing points trace the lines: on each pierced face
// the average of its vertices weighted by how much less ordered each is than the best-ordered
// one (the core melts the order), inside the face, so O(h) from the line and moving
// continuously with it.
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace topofem
{
  // One connected disclination line, summarised by its piercings.
  struct DisclinationLine
  {
    unsigned int     piercings = 0;
    dealii::Point<3> centroid;    // the mean of its piercings (not unwrapped across periodic faces)
    double           radius = 0;  // the mean distance of its piercings from the centroid (a ring's radius)
    dealii::Tensor<1, 3> velocity; // of the centroid, from the matched line of the previous detection
    double               radius_rate = 0; // d radius / dt, likewise
  };

  struct Disclinations
  {
    // The piercing points, each face once (a face between two cells of the same level is
    // evaluated from the cell with the smaller id, a hanging face from its fine side), in the
    // lexicographic order of the faces' centres.
    std::vector<dealii::Point<3>> piercings;
    // The line of each piercing (numbered by their first piercing in the order above).
    // Connected lines: two pierced faces of one cell belong to the same line (a line enters and
    // leaves a cell through two of its faces), and so do the two sides of a periodic face.
    std::vector<unsigned int> line_of_piercing;
    // The connected lines in that numbering (velocities zero until match_disclination_lines).
    std::vector<DisclinationLine> line_summaries;
  };

  // On every process; q ghosted.
  Disclinations
  find_disclinations(const dealii::DoFHandler<3> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &q,
                     MPI_Comm communicator);

  // Velocities and radius rates of `current` from `previous` (dt before): each line is matched to
  // the previous line of the nearest centroid; without previous lines they stay zero.
  void
  match_disclination_lines(std::vector<DisclinationLine> &current, const std::vector<DisclinationLine> &previous,
                           double dt);
} // namespace topofem
