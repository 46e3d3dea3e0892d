#pragma once
// A meshfree frame as the comparison sees it: particle positions, named point
// fields (any number of components), the frame's model time if the file has
// one, and, for vertex-model frames, the cells as polygons of vertex indices
// with their own fields.
#include <deal.II/base/point.h>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace topofem::compare
{
  // A problem with a data file (not with the scene): the message names the
  // file, and the line where the format is line-based. The model turns it into
  // an InputError on the scene entry that named the file.
  class DataError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  struct PointField
  {
    unsigned int        n_components = 1;
    std::vector<double> values; // point-major: values[i * n_components + c]

    std::size_t
    size() const
    {
      return values.size() / n_components;
    }

    double
    operator()(std::size_t i, unsigned int c) const
    {
      return values[i * n_components + c];
    }
  };

  struct ParticleData
  {
    std::string                       source; // the file read, for messages
    std::vector<dealii::Point<3>>     points; // 2D data have z = 0
    std::map<std::string, PointField> fields;
    std::optional<double>             time;

    // Vertex-model frames: cell -> its vertices (indices into points), and cell fields.
    std::vector<std::vector<unsigned int>> polygons;
    std::map<std::string, PointField>      cell_fields;

    std::size_t
    size() const
    {
      return points.size();
    }

    // The point field `name`; throws DataError naming the fields the file has.
    const PointField &
    field(const std::string &name) const;

    // "a, b, c": the point field names, for messages.
    std::string
    field_names() const;
  };
} // namespace topofem::compare
