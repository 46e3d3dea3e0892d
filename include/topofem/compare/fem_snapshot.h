#pragma once
// A TopoFEM field-output frame (VTU, PVTU with any number of pieces, or the
// frame of a .pvd series at a given time), rebuilt as finite element fields
// that can be evaluated anywhere, not just at the output nodes.
//
// deal.II's DataOut writes one patch per cell: (n+1)^dim nodes on an
// equidistant lattice of the reference cell (n = the output subdivisions, by
// default the FE degree), split into n^dim linear VTK cells. On each patch the
// nodal values determine the tensor-product Lagrange interpolant of degree n,
// which is the FE field itself whenever the field has degree <= n (Q2
// velocity, Q2 polarity, Q1 pressure at the default n = 2). The geometry is
// taken as the same isoparametric interpolant of the node positions, so a
// point is located by a bounding-box tree over the patches and a Newton
// inversion of that map; curved cells are followed to the degree n.
// Evaluation is therefore exact for fields of degree <= n, up to the single
// precision in which deal.II writes VTU files (relative 1e-7).
//
// Periodic directions wrap a point into the mesh's bounding box first.
//
// A snapshot may hold only a share of the frame (`Share`): the pieces
// share.index, share.index + share.count, ... of a .pvtu, or, when the frame
// has fewer pieces than shares, a contiguous share of its patches. The
// processes of a DistributedFemEvaluation each hold one share.
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor_product_polynomials.h>

#include <topofem/compare/particle_data.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkUnstructuredGrid;

namespace topofem::compare
{
  template <int dim>
  class FemSnapshot
  {
  public:
    // Reads `file`: .vtu, .pvtu, or .pvd; for a .pvd the frame whose time is
    // within `time_tolerance` of `time` (the last frame if no time is given).
    // Throws DataError with the file on anything it cannot use.
    struct Share
    {
      unsigned int index = 0, count = 1;
    };
    FemSnapshot(const std::filesystem::path &file,
                std::optional<double>        time           = std::nullopt,
                double                       time_tolerance = 1e-6,
                Share                        share          = Share());
    ~FemSnapshot();
    FemSnapshot(FemSnapshot &&) noexcept;

    // The frame read (for a .pvd: the .pvtu it names) and its time, if known.
    const std::filesystem::path &
    file() const
    {
      return frame_file;
    }
    std::optional<double>
    time() const
    {
      return frame_time;
    }

    unsigned int
    degree() const
    {
      return n_subdivisions;
    }
    // The patches this snapshot holds (all of the frame's unless shared).
    std::size_t
    n_patches() const
    {
      return patch_boxes.size();
    }
    // The box of the patches held, and the box the periodic wrap uses: the
    // same unless set_domain_box() gave the whole frame's.
    const dealii::BoundingBox<dim> &
    bounding_box() const
    {
      return local_box;
    }
    void
    set_domain_box(const dealii::BoundingBox<dim> &whole)
    {
      box = whole;
    }

    // Point fields of the file with their number of components (deal.II writes
    // vectors with 3 components in 2D, z = 0).
    const std::map<std::string, PointField> &
    fields() const
    {
      return node_fields;
    }
    const PointField &
    field(const std::string &name) const;

    void
    set_periodic(const std::array<bool, dim> &directions)
    {
      periodic = directions;
    }

    // Where a point lies: its patch and reference coordinates, or nothing if it
    // lies outside the mesh (after the periodic wrap). `outside` is how far
    // (in reference coordinates) the point lay outside the patch before it was
    // clamped onto it: 0 inside, at most 1e-5 for a point on a patch boundary
    // that the single-precision nodes put just outside.
    struct Location
    {
      unsigned int       patch;
      dealii::Point<dim> reference;
      double             outside = 0;
    };
    std::optional<Location>
    locate(const dealii::Point<dim> &x) const;

    // The components of field `name` at a located point.
    std::vector<double>
    value(const Location &where, const std::string &name) const;

    // The point wrapped into the bounding box along the periodic directions.
    dealii::Point<dim>
    wrap(const dealii::Point<dim> &x) const;

  private:
    // Appends the share `part` of the patches of a grid read from `source`.
    void
    add_patches(vtkUnstructuredGrid *grid, const std::string &source, Share part);

    std::filesystem::path                frame_file;
    std::optional<double>                frame_time;
    unsigned int                         n_subdivisions = 1;
    unsigned int                         nodes_per_patch = 1;
    std::vector<dealii::Point<dim>>      nodes; // patch-major
    std::map<std::string, PointField>    node_fields;
    std::vector<dealii::BoundingBox<dim>> patch_boxes;
    dealii::BoundingBox<dim>             local_box, box;
    std::array<bool, dim>                periodic{};
    std::unique_ptr<dealii::TensorProductPolynomials<dim>> basis;
    struct Tree;
    std::unique_ptr<Tree> tree;
  };

  // Frames of a .pvd series: (time, file) in file order.
  std::vector<std::pair<double, std::filesystem::path>>
  read_pvd(const std::filesystem::path &file);

  // The frame of a .pvd series within `time_tolerance` of `time` (the closest;
  // the last frame if no time is given); a DataError listing the frames' times
  // if there is none.
  std::pair<double, std::filesystem::path>
  pvd_frame(const std::filesystem::path &file, std::optional<double> time, double time_tolerance);
} // namespace topofem::compare
