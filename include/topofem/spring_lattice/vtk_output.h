#pragma once
// VTK XML PolyData (.vtp, ASCII) for lattices: nodes, springs as lines and
// triangles as polygons, with named point and cell fields. Written atomically.
#include <topofem/spring_lattice/lattice.h>

#include <filesystem>
#include <string>
#include <vector>

namespace topofem::spring_lattice
{
  struct Field
  {
    std::string         name;
    unsigned int        components; // 1, 3 or 9
    std::vector<double> values;     // components * (number of points or cells)
  };

  struct PolyData
  {
    std::vector<Vec3>                          points;
    std::vector<std::array<unsigned int, 2>>   lines;
    std::vector<std::array<unsigned int, 3>>   polys;
    std::vector<Field>                         point_fields;
    std::vector<Field>                         cell_fields; // lines first, then polys
  };

  void
  write_vtp(const std::filesystem::path &file, const PolyData &data);
} // namespace topofem::spring_lattice
