#pragma once
// Output of the tissue as VTK XML PolyData (.vtp, ASCII): junctions as points,
// cells as polygons, with cell data (area, perimeter, shape index, polarity,
// neighbour count) and point data (force, velocity) that ParaView shows
// directly. Written atomically.

#include <topofem/vertex_model/dynamics.h>

#include <filesystem>

namespace topofem::vertex_model
{
  // Copies the state and the results of the last Dynamics::evaluate() into the
  // tissue's property maps (positions, polarity, area, perimeter, force, velocity).
  void
  update_properties(Tissue &tissue, const State &state, const CellGeometry &geometry,
                    const std::vector<Vec3> &force, const std::vector<Vec3> &velocity);

  // Writes the tissue's mesh and property maps; `time` goes into the file's
  // TimeValue field.
  void
  write_vtp(const std::filesystem::path &file, const Tissue &tissue, double time);
} // namespace topofem::vertex_model
