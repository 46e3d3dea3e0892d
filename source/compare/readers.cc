#include <topofem/compare/readers.h>

#include "internal.h"

#include <nlohmann/json.hpp>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>

namespace topofem::compare
{
  const PointField &
  ParticleData::field(const std::string &name) const
  {
    const auto it = fields.find(name);
    if (it == fields.end())
      throw DataError(source + ": no point field '" + name + "'; the file has: " + field_names());
    return it->second;
  }

  std::string
  ParticleData::field_names() const
  {
    std::string s;
    for (const auto &[name, f] : fields)
      s += (s.empty() ? "" : ", ") + name;
    return s.empty() ? "(none)" : s;
  }

  std::string
  lower_case_extension(const std::filesystem::path &file)
  {
    std::string e = file.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
  }

  namespace
  {

    void
    require_readable(const std::filesystem::path &file)
    {
      std::ifstream in(file);
      if (!in)
        throw DataError(file.string() + ": cannot open the file");
    }

    // TopoSPAM writes the time into the .pvtp only, deal.II into the .vtu
    // pieces only, and VTK 9.1 does not pass a summary file's FieldData on:
    // so the time is also looked up in the XML text.
    std::optional<double>
    time_from_xml(const std::filesystem::path &file, const bool follow_pieces = true)
    {
      static const std::regex time(
        R"re(<DataArray[^>]*Name="(TimeValue|TIME)"[^>]*format="ascii"[^>]*>\s*([-+0-9.eE]+))re",
        std::regex::icase);
      std::smatch m;
      const std::string s = internal::read_text(file).substr(0, 65536);
      if (std::regex_search(s, m, time))
        {
          // The pattern admits "e", "+-" and 1e999, on which std::stod would throw.
          if (const auto t = internal::finite_number(m[2]))
            return t;
          throw DataError(file.string() + ": the " + std::string(m[1]) + " value '" + std::string(m[2]) +
                          "' is not a finite number");
        }
      // A parallel record without the time: its first piece may have it (one level only: pieces
      // that name each other as pieces would recurse without end).
      if (const auto pieces = internal::piece_sources(s, file.parent_path()); follow_pieces && !pieces.empty())
        if (const auto &first = pieces.front(); first != file && std::ifstream(first))
          return time_from_xml(first, false);
      return std::nullopt;
    }

  } // namespace

  ParticleData
  read_vtk_points(const std::filesystem::path &file)
  {
    require_readable(file);
    const std::string ext = lower_case_extension(file);
    internal::CapturedVtkMessages messages;
    vtkSmartPointer<vtkXMLReader> reader;
    if (ext == ".pvtp")
      reader = vtkSmartPointer<vtkXMLPPolyDataReader>::New();
    else if (ext == ".vtp")
      reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    else if (ext == ".pvtu")
      reader = vtkSmartPointer<vtkXMLPUnstructuredGridReader>::New();
    else if (ext == ".vtu")
      reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    else
      throw DataError(file.string() + ": a VTK XML point set ends in .vtp, .pvtp, .vtu or .pvtu");
    internal::check_vtk_xml_files(file, ext == ".pvtp" || ext == ".pvtu");
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPointSet *poly = vtkPointSet::SafeDownCast(reader->GetOutputDataObject(0));
    if (!messages.text().empty() || poly == nullptr)
      throw DataError(file.string() + ": not a readable VTK XML file" +
                      (messages.text().empty() ? std::string() : ":\n" + messages.text()));

    ParticleData data;
    data.source = file.string();
    const vtkIdType n = poly->GetNumberOfPoints();
    data.points.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
      {
        double x[3];
        poly->GetPoint(i, x);
        data.points[i] = dealii::Point<3>(x[0], x[1], x[2]);
      }
    data.fields = internal::numeric_arrays(poly->GetPointData(), n);
    // The polygons of a PolyData (a vertex-model frame: cells of junctions) with their cell fields.
    if (vtkPolyData *polygons = vtkPolyData::SafeDownCast(poly); polygons && polygons->GetNumberOfPolys() > 0)
      {
        vtkCellArray *cells = polygons->GetPolys();
        auto          ids   = vtkSmartPointer<vtkIdList>::New();
        for (cells->InitTraversal(); cells->GetNextCell(ids);)
          {
            std::vector<unsigned int> cell(ids->GetNumberOfIds());
            for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
              cell[k] = ids->GetId(k);
            data.polygons.push_back(std::move(cell));
          }
        if (polygons->GetNumberOfCells() == polygons->GetNumberOfPolys())
          data.cell_fields = internal::numeric_arrays(polygons->GetCellData(), data.polygons.size());
      }
    data.time = internal::time_from_field_data(poly->GetFieldData());
    if (!data.time)
      data.time = time_from_xml(file);
    return data;
  }

  namespace
  {
    std::vector<std::string>
    split_csv_line(const std::string &line)
    {
      std::vector<std::string> cells;
      std::string              cell;
      std::istringstream       in(line);
      while (std::getline(in, cell, ','))
        {
          cell.erase(0, cell.find_first_not_of(" \t\r"));
          cell.erase(cell.find_last_not_of(" \t\r") + 1);
          cells.push_back(cell);
        }
      if (!line.empty() && line.back() == ',')
        cells.emplace_back();
      return cells;
    }
  } // namespace

  ParticleData
  read_openfpm_csv(const std::filesystem::path &file)
  {
    require_readable(file);
    std::ifstream in(file);
    std::string   line;
    unsigned int  line_number = 1;
    if (!std::getline(in, line))
      throw DataError(file.string() + ": empty file (expected a header line)");
    const std::vector<std::string> header = split_csv_line(line);

    // Columns: positions (x[0].. or x, y, z) and fields (name, name_[i], name_[i][j]).
    int                                    position[3] = {-1, -1, -1};
    std::vector<std::pair<std::string, unsigned int>> column_field(header.size()); // field, component
    std::map<std::string, unsigned int>    n_components;
    static const std::regex                indices(R"(^(.*?)_?((\[[0-9]+\])+)$)");
    for (unsigned int c = 0; c < header.size(); ++c)
      {
        const std::string &h = header[c];
        if (h.empty())
          throw DataError(file.string() + ":1: column " + std::to_string(c + 1) + " has no name");
        const char *names[3][2] = {{"x[0]", "x"}, {"x[1]", "y"}, {"x[2]", "z"}};
        bool        is_position = false;
        for (unsigned int d = 0; d < 3; ++d)
          if (h == names[d][0] || h == names[d][1])
            {
              position[d] = c;
              is_position = true;
            }
        if (is_position)
          {
            column_field[c].first.clear();
            continue;
          }
        std::smatch m;
        const std::string base = std::regex_match(h, m, indices) ? std::string(m[1]) : h;
        if (base.empty()) // "[0]", "_[1]": components of no field (found by benchmarks/fuzz)
          throw DataError(file.string() + ":1: column " + std::to_string(c + 1) + " ('" + h +
                          "') has component indices but no field name");
        column_field[c]        = {base, n_components[base]++};
      }
    if (position[0] < 0 || position[1] < 0)
      throw DataError(file.string() + ":1: no position columns (x[0], x[1] as OpenFPM writes them, or x, y)");

    ParticleData data;
    data.source = file.string();
    for (const auto &[name, n] : n_components)
      data.fields[name].n_components = n;
    while (std::getline(in, line))
      {
        ++line_number;
        if (line.find_first_not_of(" \t\r") == std::string::npos)
          continue;
        const std::vector<std::string> cells = split_csv_line(line);
        if (cells.size() != header.size())
          throw DataError(file.string() + ":" + std::to_string(line_number) + ": " + std::to_string(cells.size()) +
                          " values, but the header has " + std::to_string(header.size()) + " columns");
        std::vector<double> values(cells.size());
        for (unsigned int c = 0; c < cells.size(); ++c)
          {
            std::size_t used = 0;
            try
              {
                values[c] = std::stod(cells[c], &used);
              }
            catch (const std::exception &)
              {
                used = 0;
              }
            if (used == 0 || used != cells[c].size())
              throw DataError(file.string() + ":" + std::to_string(line_number) + ": column '" + header[c] +
                              "': '" + cells[c] + "' is not a number");
          }
        dealii::Point<3> p;
        for (unsigned int d = 0; d < 3; ++d)
          if (position[d] >= 0)
            p[d] = values[position[d]];
        data.points.push_back(p);
        for (unsigned int c = 0; c < cells.size(); ++c)
          if (!column_field[c].first.empty())
            data.fields[column_field[c].first].values.push_back(values[c]);
      }
    // Each line appends a field's components in column order, which is their
    // order in the header: the values are point-major.
    return data;
  }

  namespace
  {
    // Per-item arrays of a JSON frame: numbers or equal-length number lists.
    bool
    to_field(const nlohmann::json &array, PointField &f)
    {
      if (!array.is_array() || array.empty())
        return false;
      f.n_components = array[0].is_array() ? array[0].size() : 1;
      if (f.n_components == 0)
        return false;
      for (const auto &item : array)
        {
          if (item.is_number() && f.n_components == 1)
            f.values.push_back(item.get<double>());
          else if (item.is_array() && item.size() == f.n_components)
            for (const auto &v : item)
              {
                if (!v.is_number())
                  return false;
                f.values.push_back(v.get<double>());
              }
          else
            return false;
        }
      return true;
    }
  } // namespace

  ParticleData
  read_vertex_model_json(const std::filesystem::path &file)
  {
    require_readable(file);
    const std::string s = internal::read_text(file);
    nlohmann::json    frame;
    try
      {
        frame = nlohmann::json::parse(s);
      }
    catch (const nlohmann::json::parse_error &e)
      {
        const std::size_t at   = std::min<std::size_t>(e.byte, s.size());
        const auto        line = 1 + std::count(s.begin(), s.begin() + at, '\n');
        throw DataError(file.string() + ":" + std::to_string(line) + ": not valid JSON (" + e.what() + ")");
      }
    catch (const nlohmann::json::exception &e) // found by benchmarks/fuzz: out_of_range on 1e393994613
      {
        throw DataError(file.string() + ": not a readable JSON frame (" + e.what() + ")");
      }
    for (const char *key : {"vertex_pos_a", "cell_vertex_ids"})
      if (!frame.contains(key))
        throw DataError(file.string() + ": no '" + std::string(key) +
                        "' (a TopoSPAM vertex-model frame has vertex_pos_a and cell_vertex_ids)");

    ParticleData data;
    data.source = file.string();
    PointField positions;
    if (!to_field(frame["vertex_pos_a"], positions) || (positions.n_components != 3 && positions.n_components != 1))
      throw DataError(file.string() + ": 'vertex_pos_a' is not a list of x y z positions");
    if (positions.n_components == 1) // flattened x y z
      {
        if (positions.values.size() % 3 != 0)
          throw DataError(file.string() + ": 'vertex_pos_a' has " + std::to_string(positions.values.size()) +
                          " numbers, not a multiple of 3");
        positions.n_components = 3;
      }
    for (std::size_t i = 0; i < positions.size(); ++i)
      data.points.emplace_back(positions(i, 0), positions(i, 1), positions(i, 2));

    for (const auto &ids : frame["cell_vertex_ids"])
      {
        std::vector<unsigned int> cell;
        for (const auto &id : ids)
          {
            if (!id.is_number_integer() || id.get<long>() < 0 || id.get<std::size_t>() >= data.points.size())
              throw DataError(file.string() + ": cell " + std::to_string(data.polygons.size()) +
                              " names vertex " + id.dump() + ", but there are " +
                              std::to_string(data.points.size()) + " vertices");
            cell.push_back(id.get<unsigned int>());
          }
        data.polygons.push_back(std::move(cell));
      }
    for (const auto &[key, value] : frame.items())
      {
        PointField f;
        if (key == "vertex_pos_a" || key == "cell_vertex_ids" || !to_field(value, f))
          continue;
        if (f.size() == data.polygons.size())
          data.cell_fields[key] = std::move(f);
        else if (f.size() == data.points.size())
          data.fields[key] = std::move(f);
      }
    for (const char *key : {"Num_cells", "Num_vertices"})
      if (frame.contains(key))
        {
          if (!frame[key].is_number_unsigned()) // get<> would throw json's type_error
            throw DataError(file.string() + ": " + key + " = " + frame[key].dump() + " is not a count");
          const std::size_t expected = frame[key].get<std::size_t>();
          const std::size_t found    = key[4] == 'c' ? data.polygons.size() : data.points.size();
          if (expected != found)
            throw DataError(file.string() + ": " + key + " = " + std::to_string(expected) + " but the frame has " +
                            std::to_string(found));
        }
    return data;
  }

  ParticleData
  read_meshfree(const std::filesystem::path &file, const std::string &format)
  {
    std::string f = format;
    if (f == "auto")
      {
        const std::string ext = lower_case_extension(file);
        if (ext == ".vtp" || ext == ".pvtp" || ext == ".vtu" || ext == ".pvtu")
          f = "vtk xml";
        else if (ext == ".csv")
          f = "openfpm csv";
        else if (ext == ".json")
          f = "topospam vertex json";
        else
          throw DataError(file.string() + ": unknown meshfree format '" + ext +
                          "' (.vtp, .pvtp, .vtu, .pvtu, .csv or .json; or set the format)");
      }
    if (f == "vtk xml")
      return read_vtk_points(file);
    if (f == "openfpm csv")
      return read_openfpm_csv(file);
    if (f == "topospam vertex json")
      return read_vertex_model_json(file);
    throw DataError(file.string() + ": unknown meshfree format '" + f + "'; choose one of " + meshfree_formats());
  }
} // namespace topofem::compare
