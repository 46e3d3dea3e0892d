#pragma once
// Disclination lines of a 3D nematic, found topologically. A 3D nematic line defect has no sign:
// carried around a loop that links it, the director comes back reversed (the Z2 holonomy of a
// line field), and around any other loop it comes back unchanged. Each cell face is such a
// loop through its four vertices: the director there (the eigenvector of Q's largest
// eigenvalue) is carried from vertex to vertex with the sign that keeps it closest, and the face
// is pierced when it returns reversed. The piercing points trace the lines: on each pierced face
// the point where the interpolated Q's largest eigenvalue is degenerate (the line's uniaxial
// core), the minimum of the squared eigenvalue gap over the face (a quadratic fit around the best
// of 9 x 9 samples), so that it moves continuously with the line.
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
    double               normal_speed = 0; // the mean |normal velocity| of its segments
  };

  // The piece of a line inside one cell: a line enters and leaves a cell through two of its
  // faces, so a cell with exactly two pierced faces holds the segment between their crossing
  // points (cells with more, where lines meet or pass close, hold none).
  struct DisclinationSegment
  {
    dealii::Point<3> start, end;
    unsigned int     line = 0;
    // The local velocity of the line normal to the segment, from the nearest point of the
    // previous detection's segments (zero before one exists).
    dealii::Tensor<1, 3> normal_velocity;

    dealii::Point<3>
    midpoint() const
    {
      return dealii::Point<3>((start + end) / 2);
    }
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
    // The segments, in the lexicographic order of their cells' centres.
    std::vector<DisclinationSegment> segments;
  };

  // Flags (by active cell index) of the locally owned cells with a pierced face (a line runs
  // through them); q ghosted.
  std::vector<bool>
  disclination_cells(const dealii::DoFHandler<3> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &q);

  // On every process; q ghosted.
  Disclinations
  find_disclinations(const dealii::DoFHandler<3> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &q,
                     MPI_Comm communicator);

  // Velocities and radius rates of `current` from `previous` (dt before): each line is matched to
  // the previous line of the nearest centroid; without previous lines they stay zero.
  void
  match_disclination_lines(std::vector<DisclinationLine> &current, const std::vector<DisclinationLine> &previous,
                           double dt);

  // The local normal velocities of the segments of `current` from `previous` (dt before): for
  // each segment, the displacement of its midpoint from the nearest point of any previous
  // segment, less its part along the segment, over dt (a line moving normally by d small against
  // its curvature radius has its old position nearest along the normal; periodic images are not
  // considered), and each line's normal speed. Without previous segments they stay zero.
  void
  match_disclination_segments(Disclinations &current, const std::vector<DisclinationSegment> &previous, double dt);
} // namespace topofem
