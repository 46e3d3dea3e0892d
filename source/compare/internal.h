#pragma once
// Helpers shared by the readers of this area (not installed).
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkDataSetAttributes.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>

#include <topofem/compare/particle_data.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace topofem::compare::internal
{
  // VTK reports problems through its output window; collect them while a
  // reader runs, so that they become one DataError instead of stray text.
  class CapturedVtkMessages
  {
  public:
    CapturedVtkMessages()
      : previous(vtkOutputWindow::GetInstance())
    {
      previous->Register(nullptr);
      vtkOutputWindow::SetInstance(window);
      // VTK 9 also logs errors to stderr through vtkLogger: silenced meanwhile.
      vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    }
    ~CapturedVtkMessages()
    {
      vtkLogger::SetStderrVerbosity(stderr_verbosity);
      vtkOutputWindow::SetInstance(previous);
      previous->UnRegister(nullptr);
    }
    CapturedVtkMessages(const CapturedVtkMessages &) = delete;
    CapturedVtkMessages &
    operator=(const CapturedVtkMessages &) = delete;

    std::string
    text() const
    {
      return window->GetOutput();
    }

  private:
    vtkSmartPointer<vtkStringOutputWindow> window = vtkSmartPointer<vtkStringOutputWindow>::New();
    vtkOutputWindow                       *previous;
    vtkLogger::Verbosity                   stderr_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  };

  // The model time of a data set: TopoSPAM's `TimeValue`, deal.II's `TIME`.
  inline std::optional<double>
  time_from_field_data(vtkFieldData *data)
  {
    if (data == nullptr)
      return std::nullopt;
    for (const char *name : {"TimeValue", "TIME"})
      if (vtkDataArray *a = data->GetArray(name); a != nullptr && a->GetNumberOfTuples() > 0)
        return a->GetComponent(0, 0);
    return std::nullopt;
  }

  // All of `text` as a finite number; none for "", "e", "1x", 1e999 (on which std::stod throws or
  // which it reads in part).
  inline std::optional<double>
  finite_number(const std::string &text)
  {
    char        *end = nullptr;
    const double x   = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
      return std::nullopt;
    return x;
  }

  // The whole file as text (empty if it cannot be read).
  inline std::string
  read_text(const std::filesystem::path &file)
  {
    std::ifstream      in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  // Every numeric array of a VTK data set's point (or cell) data, by name: the
  // entries first, ..., first + n_points - 1.
  inline std::map<std::string, PointField>
  numeric_arrays(vtkDataSetAttributes *data, const std::size_t n_points, const std::size_t first = 0)
  {
    std::map<std::string, PointField> fields;
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
      if (vtkDataArray *array = data->GetArray(a); array != nullptr && array->GetName() != nullptr)
        {
          PointField f;
          f.n_components = array->GetNumberOfComponents();
          f.values.resize(n_points * f.n_components);
          for (std::size_t i = 0; i < n_points; ++i)
            for (unsigned int c = 0; c < f.n_components; ++c)
              f.values[i * f.n_components + c] = array->GetComponent(first + i, c);
          fields[array->GetName()] = std::move(f);
        }
    return fields;
  }

  // The piece files a parallel VTK record (.pvtu, .pvtp) names, in order.
  inline std::vector<std::filesystem::path>
  piece_sources(const std::string &record_text, const std::filesystem::path &directory)
  {
    static const std::regex piece(R"re(<Piece\s+Source="([^"]+)")re");
    std::vector<std::filesystem::path> pieces;
    for (auto it = std::sregex_iterator(record_text.begin(), record_text.end(), piece); it != std::sregex_iterator();
         ++it)
      pieces.push_back(directory / std::string((*it)[1]));
    return pieces;
  }
  // VTK 9.1's XML readers dereference a null pointer on some malformed files (found by
  // benchmarks/fuzz): a parallel record (.pvtp, .pvtu) whose points have other than 3 components or
  // whose arrays have a component count that is not a positive number (a memcpy in
  // vtkXMLPUnstructuredDataReader::ReadPieceData), and a data array with a missing or unknown type
  // (vtkXMLReader::ReadXMLInformation, for FieldData). Such files are refused before VTK reads them:
  // every <DataArray>/<PDataArray> needs a known type and, if it has one, a component count from 1
  // to 9999; a parallel record's points, 3 components.
  inline void
  check_vtk_xml(const std::string &text, const std::filesystem::path &file, const bool parallel_record)
  {
    static const std::regex type(R"re(\btype\s*=\s*"([^"]*)")re");
    static const std::regex components(R"re(\bNumberOfComponents\s*=\s*"([^"]*)")re");
    static const std::regex known("U?Int(8|16|32|64)|Float(32|64)|String|Char|Bit");
    static const std::regex count("[1-9][0-9]{0,3}");
    for (std::size_t at = text.find("DataArray"); at != std::string::npos; at = text.find("DataArray", at + 1))
      {
        const bool p = at >= 2 && text.compare(at - 2, 2, "<P") == 0;
        if (!p && (at == 0 || text[at - 1] != '<'))
          continue; // </DataArray> or text
        const std::size_t begin = at - (p ? 2 : 1), end = std::min(text.find('>', at), text.size() - 1);
        const std::string tag   = text.substr(begin, end + 1 - begin);
        std::smatch       m;
        const std::string shown = tag.substr(0, 200);
        if (!std::regex_search(tag, m, type) || !std::regex_match(std::string(m[1]), known))
          throw DataError(file.string() + ": " + shown + " has no known type (Int8 ... UInt64, Float32, Float64, String)");
        if (std::regex_search(tag, m, components) && !std::regex_match(std::string(m[1]), count))
          throw DataError(file.string() + ": " + shown + " has NumberOfComponents=\"" + std::string(m[1]) +
                          "\" (expected a whole number from 1 to 9999)");
      }
    if (parallel_record)
      {
        static const std::regex points(R"re(<PPoints\b[^>]*>\s*<PDataArray\b([^>]*)>)re");
        std::smatch             m, c;
        const std::size_t       at = text.find("<PPoints");
        const std::string       head = at == std::string::npos ? std::string() : text.substr(at, 1000);
        const std::string       attributes = std::regex_search(head, m, points) ? std::string(m[1]) : "";
        if (!std::regex_search(attributes, c, components) || c[1] != "3")
          throw DataError(file.string() + ": the parallel record's points (<PPoints><PDataArray .../>) must have "
                          "NumberOfComponents=\"3\"");
      }
  }

  // check_vtk_xml of `file` and, for a parallel record, of the pieces it names (VTK reads them too).
  inline void
  check_vtk_xml_files(const std::filesystem::path &file, const bool parallel_record)
  {
    const std::string text = read_text(file);
    check_vtk_xml(text, file, parallel_record);
    if (parallel_record)
      for (const auto &piece : piece_sources(text, file.parent_path()))
        if (piece != file && std::ifstream(piece))
          check_vtk_xml(read_text(piece), piece, false);
  }

  // A TopoFEM frame without the field `name`, with the names it has (the keys of `fields`).
  template <typename Map>
  DataError
  missing_fem_field(const std::filesystem::path &file, const std::string &name, const Map &fields)
  {
    std::string names;
    for (const auto &entry : fields)
      names += (names.empty() ? "" : ", ") + entry.first;
    return DataError(file.string() + ": no field '" + name + "'; the file has: " + names +
                     " (the FEM run writes the fields its 'Output/Fields' lists)");
  }
} // namespace topofem::compare::internal
