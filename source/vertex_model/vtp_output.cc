#include <topofem/core/atomic_file.h>
#include <topofem/vertex_model/vtp_output.h>

#include <cmath>
#include <iomanip>

namespace topofem::vertex_model
{
  void
  update_properties(Tissue &tissue, const State &s, const CellGeometry &g,
                    const std::vector<Vec3> &force, const std::vector<Vec3> &velocity)
  {
    tissue.set_positions(s.x);
    tissue.set_polarities(s.p);
    for (const auto f : tissue.mesh.faces())
      {
        tissue.area[f]      = g.area[f];
        tissue.perimeter[f] = g.perimeter[f];
      }
    for (const auto v : tissue.mesh.vertices())
      {
        if (static_cast<std::size_t>(v) < force.size())
          tissue.force[v] = Vector(force[v].x, force[v].y, force[v].z);
        if (static_cast<std::size_t>(v) < velocity.size())
          tissue.velocity[v] = Vector(velocity[v].x, velocity[v].y, velocity[v].z);
      }
  }

  void
  write_vtp(const std::filesystem::path &file, const Tissue &tissue, const double time)
  {
    const Mesh &mesh = tissue.mesh;
    write_file_atomically(file, [&](std::ostream &out) {
      out << std::setprecision(10);
      out << "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "<PolyData>\n"
             "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
             "format=\"ascii\">"
          << time << "</DataArray></FieldData>\n";
      out << "<Piece NumberOfPoints=\"" << mesh.number_of_vertices() << "\" NumberOfPolys=\""
          << mesh.number_of_faces() << "\">\n";
      out << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto v : mesh.vertices())
        out << mesh.point(v) << '\n';
      out << "</DataArray></Points>\n<Polys>\n"
             "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const auto f : mesh.faces())
        {
          for (const auto v : mesh.vertices_around_face(mesh.halfedge(f)))
            out << static_cast<std::size_t>(v) << ' ';
          out << '\n';
        }
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      std::size_t offset = 0;
      for (const auto f : mesh.faces())
        {
          offset += mesh.degree(f);
          out << offset << '\n';
        }
      out << "</DataArray>\n</Polys>\n<CellData Scalars=\"shape index\" Vectors=\"polarity\">\n";
      out << "<DataArray type=\"Float64\" Name=\"area\" format=\"ascii\">\n";
      for (const auto f : mesh.faces())
        out << tissue.area[f] << '\n';
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"perimeter\" format=\"ascii\">\n";
      for (const auto f : mesh.faces())
        out << tissue.perimeter[f] << '\n';
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"shape index\" format=\"ascii\">\n";
      for (const auto f : mesh.faces())
        out << (tissue.area[f] > 0 ? tissue.perimeter[f] / std::sqrt(tissue.area[f]) : 0.) << '\n';
      out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"neighbours\" format=\"ascii\">\n";
      for (const auto f : mesh.faces())
        out << mesh.degree(f) << '\n';
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"polarity\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n";
      for (const auto f : mesh.faces())
        out << tissue.polarity[f] << '\n';
      out << "</DataArray>\n</CellData>\n<PointData Vectors=\"velocity\">\n"
             "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto v : mesh.vertices())
        out << tissue.velocity[v] << '\n';
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"force\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n";
      for (const auto v : mesh.vertices())
        out << tissue.force[v] << '\n';
      out << "</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    });
  }
} // namespace topofem::vertex_model
