// Reading every shipped meshfree reference format: TopoSPAM's active-fluid
// frames (.pvtp naming a .vtp piece, ASCII): particle count, field names and
// frame time as the files state them (parsed here from the XML text, not by
// VTK), particles on the (i h, j h) grid, the t = 0 polarity equal to the
// stated initial condition; the same frame rewritten by VTK in binary and
// appended form and split into 3 pieces reads back identically; OpenFPM CSV
// (a file in CSVWriter's layout) with scalar, vector and tensor properties;
// every vertex-model JSON frame (cells and vertices as stated, the stated
// Num_edges counting each edge twice (half-edges), V - E + F = 2).
// Malformed files are rejected with the file and line.

#include <topofem/compare/readers.h>

#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include "check.h"

#include <fstream>
#include <iomanip>
#include <regex>
#include <set>
#include <sstream>

using namespace topofem::compare;
using namespace compare_test;
namespace fs = std::filesystem;

namespace
{
  std::string
  text_of(const fs::path &file)
  {
    std::ifstream      in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  // What the .pvtp says, from its text: the point array names, the time, the piece.
  struct Stated
  {
    std::set<std::string> names;
    std::optional<double> time;
    std::size_t           n_points = 0;
  };

  Stated
  stated(const fs::path &pvtp)
  {
    Stated            s;
    const std::string text = text_of(pvtp);
    const std::string point_data = text.substr(text.find("<PPointData>"), text.find("</PPointData>") - text.find("<PPointData>"));
    static const std::regex name(R"re(Name="([^"]+)")re");
    for (auto it = std::sregex_iterator(point_data.begin(), point_data.end(), name); it != std::sregex_iterator(); ++it)
      s.names.insert((*it)[1]);
    if (const auto at = text.find("Name=\"TimeValue\""); at != std::string::npos)
      s.time = std::stod(text.substr(text.find('>', at) + 1));
    std::smatch piece;
    std::regex_search(text, piece, std::regex(R"re(<Piece Source="([^"]+)")re"));
    const std::string piece_text = text_of(pvtp.parent_path() / std::string(piece[1]));
    std::smatch       count;
    std::regex_search(piece_text, count, std::regex(R"re(NumberOfPoints="([0-9]+)")re"));
    s.n_points = std::stoul(count[1]);
    return s;
  }

  double
  max_difference(const ParticleData &a, const ParticleData &b)
  {
    double d = a.size() == b.size() && a.fields.size() == b.fields.size() ? 0 : 1e300;
    for (std::size_t i = 0; i < a.size() && d < 1e300; ++i)
      d = std::max(d, a.points[i].distance(b.points[i]));
    for (const auto &[name, f] : a.fields)
      {
        if (!b.fields.count(name) || b.fields.at(name).values.size() != f.values.size())
          return 1e300;
        for (std::size_t k = 0; k < f.values.size(); ++k)
          d = std::max(d, std::abs(f.values[k] - b.fields.at(name).values[k]));
      }
    return d;
  }

  void
  active_fluid_frames()
  {
    const fs::path root = fs::path(TOPOFEM_SOURCE_DIR) / "../shared/reference/topospam/active_fluid_2d";
    unsigned int   frames = 0;
    for (const std::string c : {"M1_Gd36", "M1_Gd54", "M2_Gd36", "M2_Gd54"})
      {
        const unsigned int Gd = std::stoi(c.substr(c.size() - 2));
        const double       h  = 10.0 / Gd;
        for (const auto &entry : fs::directory_iterator(root / c))
          {
            if (entry.path().extension() != ".pvtp")
              continue;
            ++frames;
            const ParticleData d = read_meshfree(entry.path());
            const Stated       s = stated(entry.path());
            std::set<std::string> names;
            for (const auto &[name, f] : d.fields)
              names.insert(name);
            bool on_grid = true;
            std::set<std::pair<long, long>> grid;
            for (const auto &p : d.points)
              {
                const long i = std::lround(p[0] / h), j = std::lround(p[1] / h);
                on_grid      = on_grid && std::abs(p[0] - i * h) < 1e-12 && std::abs(p[1] - j * h) < 1e-12 && p[2] == 0 &&
                          i >= 0 && j >= 0 && i < Gd && j < Gd;
                grid.emplace(i, j);
              }
            const std::string what = c + "/" + entry.path().filename().string();
            check(d.size() == Gd * Gd && d.size() == s.n_points && names == s.names && d.time == s.time &&
                    on_grid && grid.size() == Gd * Gd && d.field("00-Polarization").n_components == 3,
                  what + ": " + std::to_string(d.size()) + " particles on the grid, " + std::to_string(names.size()) +
                    " fields, t = " + (d.time ? std::to_string(*d.time) : "none") + " as the file states");
            if (entry.path().filename() == "Polar_0.pvtp")
              {
                // p = (sin Phi, cos Phi), Phi = (pi/2) [cos(2 pi x/L) - sin(2 pi y/L)].
                const PointField &p     = d.field("00-Polarization");
                double            error = 0;
                for (std::size_t i = 0; i < d.size(); ++i)
                  {
                    const double x = d.points[i][0], y = d.points[i][1];
                    const double phi = M_PI / 2 * (std::cos(2 * M_PI * x / 10) - std::sin(2 * M_PI * y / 10));
                    error = std::max({error, std::abs(p(i, 0) - std::sin(phi)), std::abs(p(i, 1) - std::cos(phi))});
                  }
                check(error < 1e-12 && *d.time == 0, what + ": initial polarity as stated, max error " +
                                                       std::to_string(error));
              }
            if (entry.path().filename() == "Polar_Last.pvtp")
              check(!d.time, what + ": carries no time (as the reference README says)");
          }
      }
    check(frames == 22, "read " + std::to_string(frames) + " active-fluid frames");
  }

  void
  binary_appended_and_pieces()
  {
    const fs::path source =
      fs::path(TOPOFEM_SOURCE_DIR) / "../shared/reference/topospam/active_fluid_2d/M2_Gd36/Polar_2.pvtp";
    const ParticleData original = read_meshfree(source);

    // A poly data set of the particles [begin, end) with every field.
    auto make_poly = [&](std::size_t begin, std::size_t end) {
      auto poly   = vtkSmartPointer<vtkPolyData>::New();
      auto points = vtkSmartPointer<vtkPoints>::New();
      points->SetDataTypeToDouble();
      auto vertices = vtkSmartPointer<vtkCellArray>::New(); // one vertex cell per particle, as TopoSPAM writes
      for (std::size_t i = begin; i < end; ++i)
        {
          const vtkIdType id = points->InsertNextPoint(original.points[i][0], original.points[i][1], original.points[i][2]);
          vertices->InsertNextCell(1, &id);
        }
      poly->SetPoints(points);
      poly->SetVerts(vertices);
      for (const auto &[name, f] : original.fields)
        {
          auto a = vtkSmartPointer<vtkDoubleArray>::New();
          a->SetName(name.c_str());
          a->SetNumberOfComponents(f.n_components);
          for (std::size_t i = begin; i < end; ++i)
            a->InsertNextTuple(&f.values[i * f.n_components]);
          poly->GetPointData()->AddArray(a);
        }
      auto t = vtkSmartPointer<vtkDoubleArray>::New();
      t->SetName("TimeValue");
      t->InsertNextValue(*original.time);
      poly->GetFieldData()->AddArray(t);
      return poly;
    };
    auto write = [&](vtkPolyData *poly, const fs::path &file, int mode) {
      auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      writer->SetFileName(file.c_str());
      writer->SetInputData(poly);
      writer->SetDataMode(mode);
      writer->Write();
    };

    const fs::path dir = fs::temp_directory_path() / "topofem_compare_readers";
    fs::create_directories(dir);
    const std::size_t n = original.size();
    write(make_poly(0, n), dir / "binary.vtp", vtkXMLWriter::Binary);
    write(make_poly(0, n), dir / "appended.vtp", vtkXMLWriter::Appended);
    // Three pieces (binary, appended, ASCII) and the .pvtp naming them, time in its FieldData as TopoSPAM writes it.
    std::ofstream pvtp(dir / "pieces.pvtp");
    pvtp << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
            "header_type=\"UInt64\">\n<PPolyData GhostLevel=\"0\">\n<FieldData>\n<DataArray type=\"Float64\" "
            "Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
         << std::setprecision(17) << *original.time << "</DataArray>\n</FieldData>\n<PPointData>\n";
    for (const auto &[name, f] : original.fields)
      pvtp << "<PDataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << f.n_components << "\"/>\n";
    pvtp << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n";
    const int modes[3] = {vtkXMLWriter::Binary, vtkXMLWriter::Appended, vtkXMLWriter::Ascii};
    for (unsigned int k = 0; k < 3; ++k)
      {
        const std::string piece = "pieces_" + std::to_string(k) + ".vtp";
        write(make_poly(k * n / 3, (k + 1) * n / 3), dir / piece, modes[k]);
        pvtp << "<Piece Source=\"" << piece << "\"/>\n";
      }
    pvtp << "</PPolyData>\n</VTKFile>\n";
    pvtp.close();

    unsigned int n_pieces = 0;
    for (const auto &e : fs::directory_iterator(dir))
      n_pieces += e.path().filename().string().rfind("pieces_", 0) == 0;
    check(n_pieces == 3, "wrote the frame as 3 pieces (binary, appended, ASCII)");
    for (const std::string name : {"binary.vtp", "appended.vtp", "pieces.pvtp"})
      {
        const ParticleData d = read_meshfree(dir / name);
        const double       e = max_difference(d, original);
        if (e != 0)
          std::cout << "    " << d.size() << " particles, fields: " << d.field_names() << '\n';
        check(e == 0 && d.time == original.time,
              name + ": the same particles, fields and time as the ASCII frame (max difference " +
                std::to_string(e) + ")");
      }
    fs::remove_all(dir);
  }

  void
  openfpm_csv()
  {
    const fs::path     here = fs::path(TOPOFEM_SOURCE_DIR) / "tests/compare";
    const ParticleData d    = read_meshfree(here / "openfpm_particles.csv");
    check(d.size() == 3 && d.fields.size() == 3 && d.field("density").n_components == 1 &&
            d.field("velocity").n_components == 3 && d.field("stress").n_components == 4 && !d.time,
          "OpenFPM CSV: 3 particles, density (1), velocity (3), stress (4 components)");
    check(d.points[2] == dealii::Point<3>(0.5, 0.125, 0) && d.field("velocity")(2, 1) == 250 &&
            d.field("stress")(1, 2) == 7 && d.field("density")(1, 0) == 1.5,
          "OpenFPM CSV: positions and values where the file has them");
    check_throws([&] { read_meshfree(here / "openfpm_bad_value.csv"); }, {"openfpm_bad_value.csv:3", "'abc'", "density"},
                 "OpenFPM CSV: a non-number names file, line and column");
    check_throws([&] { read_meshfree(here / "openfpm_bad_count.csv"); }, {"openfpm_bad_count.csv:3", "2 values"},
                 "OpenFPM CSV: a short line names file and line");
  }

  void
  vertex_model_frames()
  {
    const fs::path root = fs::path(TOPOFEM_SOURCE_DIR) / "../shared/reference/topospam/vertex_model/organoid_run";
    unsigned int   frames = 0, good = 0;
    for (const auto &entry : fs::directory_iterator(root))
      {
        if (entry.path().filename().string().rfind("frame_", 0) != 0)
          continue;
        ++frames;
        const ParticleData   d = read_meshfree(entry.path());
        const nlohmann::json j = nlohmann::json::parse(text_of(entry.path()));
        std::set<std::pair<unsigned, unsigned>> edges;
        for (const auto &cell : d.polygons)
          for (std::size_t k = 0; k < cell.size(); ++k)
            edges.emplace(std::min(cell[k], cell[(k + 1) % cell.size()]), std::max(cell[k], cell[(k + 1) % cell.size()]));
        const long V = d.size(), E = edges.size(), F = d.polygons.size();
        const bool ok = F == j["Num_cells"].get<long>() && V == j["Num_vertices"].get<long>() &&
                        2 * E == j["Num_edges"].get<long>() && V - E + F == 2 &&
                        d.cell_fields.count("cells_polarity") && d.cell_fields.at("cells_polarity").n_components == 3 &&
                        d.points[0][0] == j["vertex_pos_a"][0][0].get<double>();
        good += ok;
        if (!ok)
          std::cout << "  FAIL  " << entry.path() << ": V " << V << " E " << E << " F " << F << '\n';
      }
    check(frames == 14 && good == frames,
          "vertex-model JSON: " + std::to_string(good) + " of " + std::to_string(frames) +
            " frames with the stated cells, vertices, half-edges (2E), V - E + F = 2, 3-component cell polarity");
  }

  void
  bad_files()
  {
    const fs::path dir = fs::temp_directory_path();
    std::ofstream(dir / "topofem_truncated.json") << "{\"vertex_pos_a\": [[1, 2, 3],\n [4, 5";
    check_throws([&] { read_meshfree(dir / "topofem_truncated.json"); }, {"topofem_truncated.json:2", "not valid JSON"},
                 "truncated JSON: file and line");
    std::ofstream(dir / "topofem_truncated.vtp") << "<VTKFile type=\"PolyData\" version=\"1.0\">\n<PolyData>\n<Piece";
    check_throws([&] { read_meshfree(dir / "topofem_truncated.vtp"); }, {"topofem_truncated.vtp", "not a readable"},
                 "truncated VTP: named, not a crash");
    check_throws([&] { read_meshfree(dir / "topofem_does_not_exist.vtp"); }, {"topofem_does_not_exist.vtp", "cannot open"},
                 "missing file");
    std::ofstream(dir / "topofem_frame.xyz") << "1 2 3\n";
    check_throws([&] { read_meshfree(dir / "topofem_frame.xyz"); }, {"topofem_frame.xyz", "unknown meshfree format"},
                 "unknown extension");
    fs::remove(dir / "topofem_truncated.json");
    fs::remove(dir / "topofem_truncated.vtp");
    fs::remove(dir / "topofem_frame.xyz");
  }
} // namespace

int
main()
{
  active_fluid_frames();
  binary_appended_and_pieces();
  openfpm_csv();
  vertex_model_frames();
  bad_files();
  std::cout << (failures == 0 ? "all passed" : std::to_string(failures) + " failed") << std::endl;
  return failures == 0 ? 0 : 1;
}
