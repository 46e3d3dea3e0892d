#include <topofem/core/atomic_file.h>
#include <topofem/spring_lattice/vtk_output.h>

#include <iomanip>
#include <stdexcept>

namespace topofem::spring_lattice
{
  namespace
  {
    void
    write_fields(std::ostream &out, const std::vector<Field> &fields, std::size_t n)
    {
      for (const Field &f : fields)
        {
          if (f.values.size() != f.components * n)
            throw std::logic_error("VTP field '" + f.name + "' has the wrong size");
          out << "        <DataArray type=\"Float64\" Name=\"" << f.name
              << "\" NumberOfComponents=\"" << f.components << "\" format=\"ascii\">\n";
          for (std::size_t k = 0; k < f.values.size(); ++k)
            out << f.values[k] << ((k + 1) % f.components == 0 ? '\n' : ' ');
          out << "        </DataArray>\n";
        }
    }

    template <std::size_t N>
    void
    write_cells(std::ostream &out, const char *tag, const std::vector<std::array<unsigned int, N>> &cells)
    {
      if (cells.empty())
        return;
      out << "      <" << tag << ">\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const auto &c : cells)
        for (std::size_t k = 0; k < N; ++k)
          out << c[k] << (k + 1 == N ? '\n' : ' ');
      out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < cells.size(); ++k)
        out << N * (k + 1) << '\n';
      out << "        </DataArray>\n      </" << tag << ">\n";
    }
  } // namespace

  void
  write_vtp(const std::filesystem::path &file, const PolyData &d)
  {
    write_file_atomically(file, [&](std::ostream &out) {
      out << std::setprecision(10);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          << "  <PolyData>\n    <Piece NumberOfPoints=\"" << d.points.size()
          << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << d.lines.size()
          << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << d.polys.size() << "\">\n";
      out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const Vec3 &p : d.points)
        out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      out << "        </DataArray>\n      </Points>\n";
      out << "      <PointData>\n";
      write_fields(out, d.point_fields, d.points.size());
      out << "      </PointData>\n      <CellData>\n";
      write_fields(out, d.cell_fields, d.lines.size() + d.polys.size());
      out << "      </CellData>\n";
      write_cells(out, "Lines", d.lines);
      write_cells(out, "Polys", d.polys);
      out << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
    });
  }
} // namespace topofem::spring_lattice
