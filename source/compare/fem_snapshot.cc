#include <deal.II/base/polynomial.h>
#include <deal.II/base/tensor.h>
#include <deal.II/numerics/rtree.h>

#include <topofem/compare/fem_snapshot.h>

#include "internal.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace topofem::compare
{
  std::vector<std::pair<double, std::filesystem::path>>
  read_pvd(const std::filesystem::path &file)
  {
    if (!std::ifstream(file))
      throw DataError(file.string() + ": cannot open the file");
    const std::string s = internal::read_text(file);

    static const std::regex data_set(R"(<DataSet\s([^>]*)>)");
    static const std::regex attribute(R"re((\w+)\s*=\s*"([^"]*)")re");
    std::vector<std::pair<double, std::filesystem::path>> frames;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), data_set); it != std::sregex_iterator(); ++it)
      {
        const std::string attributes = (*it)[1];
        std::map<std::string, std::string> a;
        for (auto at = std::sregex_iterator(attributes.begin(), attributes.end(), attribute);
             at != std::sregex_iterator();
             ++at)
          a[(*at)[1]] = (*at)[2];
        if (!a.count("timestep") || !a.count("file"))
          throw DataError(file.string() + ": a <DataSet> without timestep or file");
        // Not std::stod: it throws std::invalid_argument on timestep="x" (tests/core/fuzz_regressions).
        const auto t = internal::finite_number(a["timestep"]);
        if (!t)
          throw DataError(file.string() + ": a <DataSet> with timestep=\"" + a["timestep"] + "\", not a finite number");
        frames.emplace_back(*t, file.parent_path() / a["file"]);
      }
    if (frames.empty())
      throw DataError(file.string() + ": no <DataSet> frames (not a .pvd time series?)");
    return frames;
  }

  std::pair<double, std::filesystem::path>
  pvd_frame(const std::filesystem::path &file, const std::optional<double> time, const double time_tolerance)
  {
    const auto frames = read_pvd(file);
    if (!time)
      return frames.back();
    auto chosen = frames.end();
    for (auto f = frames.begin(); f != frames.end(); ++f)
      if (std::abs(f->first - *time) <= time_tolerance &&
          (chosen == frames.end() || std::abs(f->first - *time) < std::abs(chosen->first - *time)))
        chosen = f;
    if (chosen == frames.end())
      {
        std::string times;
        for (const auto &f : frames)
          times += (times.empty() ? "" : ", ") + std::to_string(f.first);
        throw DataError(file.string() + ": no frame at t = " + std::to_string(*time) + " (within " +
                        std::to_string(time_tolerance) + "); its frames are at t = " + times);
      }
    return *chosen;
  }

  template <int dim>
  struct FemSnapshot<dim>::Tree
  {
    dealii::RTree<std::pair<dealii::BoundingBox<dim>, unsigned int>> rtree;
  };

  namespace
  {
    std::string
    lower_extension(const std::filesystem::path &file)
    {
      std::string e = file.extension().string();
      for (char &c : e)
        c = std::tolower(static_cast<unsigned char>(c));
      return e;
    }

    // n such that the file's points and cells are P (n+1)^dim and P n^dim.
    unsigned int
    patch_subdivisions(std::size_t n_points, std::size_t n_cells, int dim)
    {
      for (unsigned int n = 1; n <= 16; ++n)
        {
          const std::size_t per_patch = std::pow(n + 1, dim), cells = std::pow(n, dim);
          if (n_points % per_patch == 0 && n_points / per_patch * cells == n_cells)
            return n;
        }
      return 0;
    }
  } // namespace

  template <int dim>
  FemSnapshot<dim>::FemSnapshot(const std::filesystem::path &file,
                                const std::optional<double>  time,
                                const double                 time_tolerance,
                                const Share                  share)
  {
    frame_file = file;
    if (lower_extension(file) == ".pvd")
      {
        const auto chosen = pvd_frame(file, time, time_tolerance);
        frame_file        = chosen.second;
        frame_time        = chosen.first;
      }

    const std::string ext = lower_extension(frame_file);
    if (ext != ".vtu" && ext != ".pvtu")
      throw DataError(frame_file.string() + ": a TopoFEM frame is a .vtu, .pvtu or .pvd file");
    if (!std::ifstream(frame_file))
      throw DataError(frame_file.string() + ": cannot open the file");
    if (share.count == 0 || share.index >= share.count)
      throw DataError(frame_file.string() + ": share " + std::to_string(share.index) + " of " +
                      std::to_string(share.count) + " does not exist");

    // A share of a parallel record's pieces, if there are enough of them.
    internal::check_vtk_xml_files(frame_file, ext == ".pvtu");
    const std::vector<std::filesystem::path> pieces =
      ext == ".pvtu" ? internal::piece_sources(internal::read_text(frame_file), frame_file.parent_path())
                     : std::vector<std::filesystem::path>();
    const bool by_piece = share.count > 1 && pieces.size() >= share.count;

    // Reads a .vtu or (whole) .pvtu file.
    auto read = [&](const std::filesystem::path &f, bool parallel_record) {
      internal::CapturedVtkMessages messages;
      vtkSmartPointer<vtkXMLReader> reader;
      if (parallel_record)
        reader = vtkSmartPointer<vtkXMLPUnstructuredGridReader>::New();
      else
        reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
      reader->SetFileName(f.c_str());
      reader->Update();
      vtkSmartPointer<vtkUnstructuredGrid> grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
      if (!messages.text().empty() || grid == nullptr)
        throw DataError(f.string() + ": not a readable VTK unstructured grid" +
                        (messages.text().empty() ? std::string() : ":\n" + messages.text()));
      return grid;
    };

    std::size_t n_cells_read = 0;
    if (by_piece)
      for (std::size_t k = share.index; k < pieces.size(); k += share.count)
        {
          if (!std::ifstream(pieces[k]))
            throw DataError(frame_file.string() + ": cannot open its piece " + pieces[k].string());
          const auto grid = read(pieces[k], false);
          n_cells_read += grid->GetNumberOfCells();
          add_patches(grid, pieces[k].string(), Share());
        }
    else
      {
        const auto grid = read(frame_file, ext == ".pvtu");
        n_cells_read    = grid->GetNumberOfCells();
        add_patches(grid, frame_file.string(), share);
      }
    // (One share of a frame may hold nothing: a process that owned no cells.)
    if (n_cells_read == 0 && share.count == 1)
      throw DataError(frame_file.string() + ": not a readable VTK unstructured grid with cells");
    box = local_box;

    // Equidistant Lagrange basis of degree n, numbered lexicographically as
    // DataOut numbers a patch's nodes.
    std::vector<dealii::Point<1>> support(n_subdivisions + 1);
    for (unsigned int i = 0; i <= n_subdivisions; ++i)
      support[i](0) = double(i) / n_subdivisions;
    basis = std::make_unique<dealii::TensorProductPolynomials<dim>>(
      dealii::Polynomials::generate_complete_Lagrange_basis(support));

    std::vector<std::pair<dealii::BoundingBox<dim>, unsigned int>> leaves;
    for (std::size_t p = 0; p < patch_boxes.size(); ++p)
      leaves.emplace_back(patch_boxes[p], p);
    tree        = std::make_unique<Tree>();
    tree->rtree = dealii::pack_rtree(leaves);
  }

  template <int dim>
  void
  FemSnapshot<dim>::add_patches(vtkUnstructuredGrid *grid,
                                const std::string   &source,
                                const Share          part)
  {
    if (!frame_time)
      frame_time = internal::time_from_field_data(grid->GetFieldData());

    // The patch structure of deal.II's output (see the header).
    const std::size_t  n_points = grid->GetNumberOfPoints(), n_cells = grid->GetNumberOfCells();
    if (n_cells == 0)
      return; // an empty piece (a process that owned no cells)
    const unsigned int n   = patch_subdivisions(n_points, n_cells, dim);
    const int cell_type    = dim == 2 ? VTK_QUAD : VTK_HEXAHEDRON;
    if (n == 0 || grid->GetCellType(0) != cell_type)
      throw DataError(source + ": " + std::to_string(n_points) + " points and " + std::to_string(n_cells) +
                      " cells of type " + std::to_string(grid->GetCellType(0)) +
                      " are not deal.II patches of linear " + (dim == 2 ? "quadrilaterals" : "hexahedra") + " in " +
                      std::to_string(dim) + "D (written by TopoFEM with 'Dimension = " + std::to_string(dim) + "'?)");
    if (!nodes.empty() && n != n_subdivisions)
      throw DataError(source + ": patches of " + std::to_string(n) + " subdivisions, the frame's other pieces " +
                      std::to_string(n_subdivisions));
    n_subdivisions                    = n;
    nodes_per_patch                   = std::pow(n + 1, dim);
    const std::size_t cells_per_patch = std::pow(n, dim);
    for (vtkIdType c = 0; c < static_cast<vtkIdType>(n_cells); ++c)
      {
        vtkIdType        n_ids;
        const vtkIdType *ids;
        grid->GetCellPoints(c, n_ids, ids);
        const std::size_t patch = c / cells_per_patch;
        for (vtkIdType k = 0; k < n_ids; ++k)
          if (static_cast<std::size_t>(ids[k]) / nodes_per_patch != patch || grid->GetCellType(c) != cell_type)
            throw DataError(source + ": cell " + std::to_string(c) +
                            " does not belong to one deal.II patch (not a TopoFEM output?)");
      }

    const std::size_t n_patch = n_points / nodes_per_patch, first = n_patch * part.index / part.count,
                      end = n_patch * (part.index + 1) / part.count;
    if (first >= end)
      return;
    const std::size_t node_begin = first * nodes_per_patch, node_end = end * nodes_per_patch;
    const std::size_t previous   = nodes.size();
    for (std::size_t i = node_begin; i < node_end; ++i)
      {
        double x[3];
        grid->GetPoint(i, x);
        dealii::Point<dim> X;
        for (int d = 0; d < dim; ++d)
          X[d] = x[d];
        nodes.push_back(X);
      }
    const auto fields = internal::numeric_arrays(grid->GetPointData(), node_end - node_begin, node_begin);
    if (previous > 0)
      {
        bool same = fields.size() == node_fields.size();
        for (const auto &[name, f] : fields)
          same = same && node_fields.count(name) && node_fields[name].n_components == f.n_components;
        if (!same)
          throw DataError(source + ": its fields differ from those of the frame's other pieces");
      }
    for (const auto &[name, f] : fields)
      {
        PointField &kept  = node_fields[name];
        kept.n_components = f.n_components;
        kept.values.insert(kept.values.end(), f.values.begin(), f.values.end());
      }

    for (std::size_t p = previous / nodes_per_patch; p < nodes.size() / nodes_per_patch; ++p)
      {
        std::vector<dealii::Point<dim>> corners(nodes.begin() + p * nodes_per_patch,
                                                nodes.begin() + (p + 1) * nodes_per_patch);
        dealii::BoundingBox<dim> b(corners);
        // Room for a curved (degree n) boundary between the nodes and for the
        // single-precision node positions.
        double size = 0;
        for (int d = 0; d < dim; ++d)
          size = std::max(size, b.side_length(d));
        if (p == 0)
          local_box = b;
        else
          local_box.merge_with(b);
        b.extend(0.05 * size + 1e-6);
        patch_boxes.push_back(b);
      }
  }

  template <int dim>
  FemSnapshot<dim>::~FemSnapshot() = default;

  template <int dim>
  FemSnapshot<dim>::FemSnapshot(FemSnapshot &&) noexcept = default;

  template <int dim>
  const PointField &
  FemSnapshot<dim>::field(const std::string &name) const
  {
    const auto it = node_fields.find(name);
    if (it == node_fields.end())
      throw internal::missing_fem_field(frame_file, name, node_fields);
    return it->second;
  }

  template <int dim>
  dealii::Point<dim>
  FemSnapshot<dim>::wrap(const dealii::Point<dim> &x) const
  {
    dealii::Point<dim> y = x;
    for (int d = 0; d < dim; ++d)
      if (periodic[d])
        {
          const double lo = box.lower_bound(d), length = box.upper_bound(d) - lo;
          y[d] = lo + std::fmod(x[d] - lo, length);
          if (y[d] < lo)
            y[d] += length;
        }
    return y;
  }

  template <int dim>
  std::optional<typename FemSnapshot<dim>::Location>
  FemSnapshot<dim>::locate(const dealii::Point<dim> &x_in) const
  {
    const dealii::Point<dim> x = wrap(x_in);
    std::vector<std::pair<dealii::BoundingBox<dim>, unsigned int>> candidates;
    tree->rtree.query(boost::geometry::index::intersects(x), std::back_inserter(candidates));

    std::optional<Location> best;
    double                  best_violation = std::numeric_limits<double>::max();
    std::vector<double>                     values(nodes_per_patch);
    std::vector<dealii::Tensor<1, dim>>     grads(nodes_per_patch);
    std::vector<dealii::Tensor<2, dim>>     unused2;
    std::vector<dealii::Tensor<3, dim>>     unused3;
    std::vector<dealii::Tensor<4, dim>>     unused4;
    for (const auto &[b, patch] : candidates)
      {
        // Newton on the isoparametric map X(xi) = sum_k X_k phi_k(xi) = x.
        dealii::Point<dim> xi;
        for (int d = 0; d < dim; ++d)
          xi[d] = 0.5;
        bool converged = false;
        for (unsigned int it = 0; it < 40 && !converged; ++it)
          {
            basis->evaluate(xi, values, grads, unused2, unused3, unused4);
            dealii::Tensor<1, dim> residual = -x;
            dealii::Tensor<2, dim> jacobian;
            for (unsigned int k = 0; k < nodes_per_patch; ++k)
              {
                const dealii::Point<dim> &X = nodes[patch * nodes_per_patch + k];
                residual += values[k] * X;
                jacobian += dealii::outer_product(X, grads[k]);
              }
            if (std::abs(dealii::determinant(jacobian)) < 1e-300)
              break;
            const dealii::Tensor<1, dim> step = dealii::invert(jacobian) * residual;
            xi -= step;
            converged = step.norm() < 1e-13;
            if (xi.norm() > 10) // far outside this patch
              break;
          }
        double violation = 0;
        for (int d = 0; d < dim; ++d)
          violation = std::max({violation, -xi[d], xi[d] - 1});
        if (violation <= 1e-9)
          return Location{patch, xi, 0.0};
        if (violation < best_violation)
          {
            best_violation = violation;
            best           = Location{patch, xi, violation};
          }
      }
    // Points on a patch boundary that single-precision nodes put just outside.
    if (best && best_violation < 1e-5)
      {
        for (int d = 0; d < dim; ++d)
          best->reference[d] = std::clamp(best->reference[d], 0.0, 1.0);
        return best;
      }
    return std::nullopt;
  }

  template <int dim>
  std::vector<double>
  FemSnapshot<dim>::value(const Location &where, const std::string &name) const
  {
    const PointField   &f = field(name);
    std::vector<double> result(f.n_components, 0.0);
    for (unsigned int k = 0; k < nodes_per_patch; ++k)
      {
        const double phi = basis->compute_value(k, where.reference);
        for (unsigned int c = 0; c < f.n_components; ++c)
          result[c] += phi * f(where.patch * nodes_per_patch + k, c);
      }
    return result;
  }

  template class FemSnapshot<2>;
  template class FemSnapshot<3>;
} // namespace topofem::compare
