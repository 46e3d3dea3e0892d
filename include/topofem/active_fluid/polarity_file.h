#pragma once
// The initial polarity read from a file ("Initial polarity/File"):
// - a TopoFEM field output (.vtu, .pvtu, or the last frame of a .pvd): its FE
//   field is rebuilt cell by cell and evaluated exactly (compare::FemSnapshot;
//   single precision, as deal.II writes VTU);
// - meshfree point data (.vtp, .pvtp, .csv as TopoSPAM/OpenFPM write them):
//   moving least squares of the particles (compare::MeshfreeFunction, third
//   order, periodic images along periodic mesh directions).
// The file is read and checked when the scene is parsed (missing file, field,
// wrong dimension), so that nothing runs on bad input; the interpolant is
// bound to the mesh (its box and periodic directions) when the run starts.
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/function.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace topofem
{
  template <int dim>
  class PolarityFile
  {
  public:
    // `entry` is the scene entry that names the file (for messages); `field`
    // the point array, or "auto": "polarity" (TopoFEM) or "00-Polarization"
    // (TopoSPAM), whichever the file has. Throws InputError.
    PolarityFile(const std::string &entry, const std::string &name, const std::string &field);
    ~PolarityFile();

    // The frame's model time, if the file has one.
    std::optional<double>
    time() const;

    // "file (field 'f', 2916 particles, moving least squares)" and the like.
    std::string
    description() const;

    // The raw field (dim components) on the mesh with bounding box `box` and the
    // given periodic directions. Throws InputError on `entry` where a mesh point
    // lies outside the file's data.
    std::shared_ptr<const dealii::Function<dim>>
    bind(const dealii::BoundingBox<dim> &box, const std::array<bool, dim> &periodic) const;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace topofem
