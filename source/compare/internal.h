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
