#pragma once
// Readers of meshfree data (TopoSPAM / OpenFPM), each returning ParticleData
// and throwing DataError with the file (and line) on malformed input:
// - VTK XML PolyData, .vtp or a .pvtp naming any number of pieces, ASCII,
//   binary or appended (VTK's own readers); the time is the field array
//   `TimeValue` (or `TIME`) if the file has one. The points of an unstructured
//   grid (.vtu, .pvtu: e.g. TopoFEM's own output nodes) read the same way.
// - OpenFPM CSV (CSVWriter): header `x[0],x[1][,x[2]],prop,vec_[0],vec_[1],...`,
//   one particle per line; `name_[i]` (and `name_[i][j]`) columns form one field
//   with components; plain `x,y,z` position columns are accepted too, so that
//   TopoSPAM's node tables read as particles.
// - TopoSPAM vertex-model JSON frames (`organoid`): vertices `vertex_pos_a`,
//   cells `cell_vertex_ids`, cell fields `cells_polarity` (3 components) and
//   every other per-cell or per-vertex array.
#include <topofem/compare/particle_data.h>

#include <filesystem>
#include <string>

namespace topofem::compare
{
  ParticleData
  read_vtk_points(const std::filesystem::path &file);

  ParticleData
  read_openfpm_csv(const std::filesystem::path &file);

  ParticleData
  read_vertex_model_json(const std::filesystem::path &file);

  // "auto" picks by extension (.vtp/.pvtp/.vtu/.pvtu, .csv, .json); otherwise
  // one of "vtk xml", "openfpm csv", "topospam vertex json".
  ParticleData
  read_meshfree(const std::filesystem::path &file, const std::string &format = "auto");

  // The file's extension in lower case (".pvtp").
  std::string
  lower_case_extension(const std::filesystem::path &file);

  // The formats for a Patterns::Selection.
  inline const char *
  meshfree_formats()
  {
    return "auto|vtk xml|openfpm csv|topospam vertex json";
  }
} // namespace topofem::compare
