#pragma once
// Topological defects of the polarity field. 2D: point defects, the cells
// around whose vertices p turns by +-2 pi, located at the zero of the bilinear
// interpolant of p. 3D: line defects, traced as curves: each cell face around
// whose vertices the projection of p onto the face turns by +-2 pi is pierced
// at the zero of the interpolated projection; the piercing points of a cell
// are joined into segments, and segments sharing points (or periodic images)
// into lines.
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <filesystem>
#include <optional>
#include <vector>

namespace topofem
{
  struct PointDefect
  {
    dealii::Point<2> position;
    int              charge; // +1 or -1
  };

  struct DefectLine
  {
    // Polylines; a line crossing a periodic boundary continues in a new piece.
    std::vector<std::vector<dealii::Point<3>>> pieces;
    bool                                        closed = false; // a loop (no free ends)
    double                                      length = 0;
  };

  template <int dim>
  struct Defects
  {
    std::vector<PointDefect> points;           // 2D, every process holds all
    double                   pierced_faces = 0; // 3D, each (active) face counted once
    std::vector<DefectLine>  lines;            // 3D, every process holds all
    // Locally owned active cells (by active_cell_index) that hold a point defect (2D) or
    // have a pierced face (3D): where the mesh must resolve the core.
    std::vector<bool>        core_cells;

    double
    line_length() const;
  };

  // p: the polarity (vertex DoFs of a vector FE_Q), with ghost entries.
  // trace_lines (3D): also join the pierced faces into lines.
  template <int dim>
  Defects<dim>
  find_defects(const dealii::DoFHandler<dim> &dof_handler, const dealii::TrilinosWrappers::MPI::Vector &p,
               bool trace_lines, MPI_Comm communicator);

  // Writes one frame: 2D a CSV table (x, y, charge), 3D a VTK PolyData file
  // of the lines (cell data: line id, closed, length). Atomically.
  void
  write_defects(const std::filesystem::path &file, const Defects<2> &defects, double time);
  void
  write_defects(const std::filesystem::path &file, const Defects<3> &defects, double time);

  namespace defect_geometry
  {
    // Vertex values of a 2-vector field on a quadrilateral, deal.II vertex order
    // (lexicographic: (0,0), (1,0), (0,1), (1,1)).
    using QuadValues = std::array<dealii::Tensor<1, 2>, 4>;

    // The turning of the field along the boundary, in units of 2 pi.
    int
    winding_number(const QuadValues &q);

    // The zero of the bilinear interpolant in reference coordinates (damped Newton
    // from the centre); none if it is degenerate (Jacobian below 1e-3 of the
    // largest |q|^2: a field winding by round-off) or outside the square.
    std::optional<dealii::Point<2>>
    bilinear_zero(const QuadValues &q);
  } // namespace defect_geometry
} // namespace topofem
