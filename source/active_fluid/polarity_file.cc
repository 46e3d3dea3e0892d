#include <deal.II/lac/vector.h>

#include <topofem/active_fluid/polarity_file.h>
#include <topofem/compare/fem_snapshot.h>
#include <topofem/compare/meshfree_function.h>
#include <topofem/compare/readers.h>
#include <topofem/core/input_error.h>
#include <topofem/core/input_file.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace topofem
{
  template <int dim>
  struct PolarityFile<dim>::Data
  {
    std::string                                entry, field;
    std::filesystem::path                      file;
    std::shared_ptr<compare::FemSnapshot<dim>> snapshot;  // TopoFEM output
    std::shared_ptr<compare::ParticleData>     particles; // meshfree points
  };

  namespace
  {
    // The field name `wanted` ("auto": the first of the usual names the file has).
    std::string
    choose_field(const std::map<std::string, compare::PointField> &fields, const std::string &wanted,
                 const std::string &file)
    {
      if (wanted != "auto")
        return wanted;
      for (const char *name : {"polarity", "00-Polarization"})
        if (fields.count(name))
          return name;
      std::string names;
      for (const auto &[n, f] : fields)
        names += (names.empty() ? "" : ", ") + n;
      throw compare::DataError(file + ": neither 'polarity' (TopoFEM) nor '00-Polarization' (TopoSPAM); the file has: " +
                               (names.empty() ? "(none)" : names) + ". Name the field in 'Field'");
    }

    // A polarity of a `dim`-dimensional run needs dim components; a 2D run
    // accepts 3 with z = 0 (deal.II and TopoSPAM write 2D vectors so).
    template <int dim>
    void
    check_components(const compare::PointField &f, const std::string &what)
    {
      if (f.n_components < dim)
        throw compare::DataError(what + " has " + std::to_string(f.n_components) + " component(s); a " +
                                 std::to_string(dim) + "D polarity needs " + std::to_string(dim) +
                                 (dim == 2 ? " (or 3 with z = 0)" : ""));
      if (dim == 2 && f.n_components >= 3)
        {
          double largest_z = 0, largest = 0;
          for (std::size_t i = 0; i < f.size(); ++i)
            {
              largest_z = std::max(largest_z, std::abs(f(i, 2)));
              largest   = std::max(largest, std::abs(f(i, 0)) + std::abs(f(i, 1)) + std::abs(f(i, 2)));
            }
          if (largest_z > 1e-6 * std::max(largest, 1e-300))
            throw compare::DataError(what + " has a z component up to " + std::to_string(largest_z) +
                                     ": a 3D field, but the scene is 2D");
        }
    }

    // Exact evaluation of a TopoFEM frame at any point of its mesh.
    template <int dim>
    class SnapshotFunction : public dealii::Function<dim>
    {
    public:
      SnapshotFunction(std::shared_ptr<compare::FemSnapshot<dim>> snapshot, std::string field, std::string entry)
        : dealii::Function<dim>(dim)
        , snapshot(std::move(snapshot))
        , field(std::move(field))
        , entry(std::move(entry))
      {}
      void
      vector_value(const dealii::Point<dim> &x, dealii::Vector<double> &values) const override
      {
        const auto where = snapshot->locate(x);
        if (!where)
          {
            std::ostringstream s;
            s << snapshot->file().string() << ": the mesh point (" << x
              << ") lies outside the mesh of the file; the scene's domain must lie within the file's";
            throw InputError(entry, s.str());
          }
        const std::vector<double> v = snapshot->value(*where, field);
        for (unsigned int d = 0; d < dim; ++d)
          values[d] = v[d];
      }
      double
      value(const dealii::Point<dim> &x, const unsigned int component) const override
      {
        dealii::Vector<double> v(dim);
        vector_value(x, v);
        return v[component];
      }

    private:
      std::shared_ptr<compare::FemSnapshot<dim>> snapshot;
      std::string                                field, entry;
    };
  } // namespace

  template <int dim>
  PolarityFile<dim>::PolarityFile(const std::string &entry, const std::string &name, const std::string &field)
    : data(std::make_unique<Data>())
  {
    data->entry = entry;
    data->file  = existing_input_file(entry, name);
    const std::string ext = compare::lower_case_extension(data->file);
    try
      {
        if (ext == ".vtu" || ext == ".pvtu" || ext == ".pvd")
          {
            data->snapshot = std::make_shared<compare::FemSnapshot<dim>>(data->file);
            data->field    = choose_field(data->snapshot->fields(), field, data->snapshot->file().string());
            check_components<dim>(data->snapshot->field(data->field),
                                  data->snapshot->file().string() + ": the field '" + data->field + "'");
          }
        else if (ext == ".vtp" || ext == ".pvtp" || ext == ".csv")
          {
            data->particles = std::make_shared<compare::ParticleData>(compare::read_meshfree(data->file));
            const compare::ParticleData &p = *data->particles;
            // Moving least squares (bind) needs 3 (dim + 1) (dim + 2) / 2 neighbours; found by
            // benchmarks/fuzz: fewer escaped bind() as a DataError when the run had started.
            if (const std::size_t needed = 3 * (dim + 1) * (dim + 2) / 2; p.size() < needed)
              throw compare::DataError(data->file.string() + ": " + std::to_string(p.size()) +
                                       " particles; moving least squares needs at least " + std::to_string(needed));
            data->field = choose_field(p.fields, field, data->file.string());
            check_components<dim>(p.field(data->field), data->file.string() + ": the field '" + data->field + "'");
            // Planar data for a 3D scene, or spatial data for a 2D scene, are refused.
            double z_min = p.points[0][2], z_max = z_min, extent = 0;
            for (const auto &x : p.points)
              {
                z_min  = std::min(z_min, x[2]);
                z_max  = std::max(z_max, x[2]);
                extent = std::max(extent, x.distance(p.points[0]));
              }
            if (dim == 2 && z_max - z_min > 1e-9 * std::max(extent, 1.0))
              throw compare::DataError(data->file.string() + ": the points span z in [" + std::to_string(z_min) + ", " +
                                       std::to_string(z_max) + "]: 3D data, but the scene is 2D");
            if (dim == 3 && z_max - z_min <= 1e-9 * std::max(extent, 1.0))
              throw compare::DataError(data->file.string() + ": all points lie in the plane z = " +
                                       std::to_string(z_min) + ": 2D data, but the scene is 3D");
          }
        else
          throw compare::DataError("unknown format of " + data->file.string() +
                                   "; a TopoFEM output is .vtu, .pvtu or .pvd, meshfree point data .vtp, .pvtp or .csv");
      }
    catch (const compare::DataError &e)
      {
        throw InputError(entry, e.what());
      }
  }

  template <int dim>
  PolarityFile<dim>::~PolarityFile() = default;

  template <int dim>
  std::optional<double>
  PolarityFile<dim>::time() const
  {
    return data->snapshot ? data->snapshot->time() : data->particles->time;
  }

  template <int dim>
  std::string
  PolarityFile<dim>::description() const
  {
    std::ostringstream s;
    if (data->snapshot)
      s << data->snapshot->file().string() << " (field '" << data->field << "', " << data->snapshot->n_patches()
        << " cells of degree " << data->snapshot->degree() << ", evaluated exactly)";
    else
      s << data->file.string() << " (field '" << data->field << "', " << data->particles->size()
        << " particles, moving least squares)";
    return s.str();
  }

  template <int dim>
  std::shared_ptr<const dealii::Function<dim>>
  PolarityFile<dim>::bind(const dealii::BoundingBox<dim> &box, const std::array<bool, dim> &periodic) const
  {
    if (data->snapshot)
      {
        // Wrap into the file's own box along the periodic directions.
        data->snapshot->set_periodic(periodic);
        return std::make_shared<SnapshotFunction<dim>>(data->snapshot, data->field, data->entry);
      }
    // Along a direction that is not periodic the particles must cover the
    // mesh (up to about two particle spacings: the particles of a grid need
    // not sit on the boundary); moving least squares would extrapolate.
    const compare::ParticleData &p = *data->particles;
    dealii::Point<dim>           lo, hi;
    for (int d = 0; d < dim; ++d)
      {
        lo[d] = hi[d] = p.points[0][d];
        for (const auto &x : p.points)
          {
            lo[d] = std::min(lo[d], x[d]);
            hi[d] = std::max(hi[d], x[d]);
          }
      }
    double volume = 1;
    for (int d = 0; d < dim; ++d)
      volume *= std::max(hi[d] - lo[d], 1e-300);
    const double spacing = std::pow(volume / p.size(), 1.0 / dim);
    for (int d = 0; d < dim; ++d)
      if (!periodic[d] &&
          (box.lower_bound(d) < lo[d] - 2 * spacing || box.upper_bound(d) > hi[d] + 2 * spacing))
        {
          std::ostringstream s;
          s << data->file.string() << ": the particles cover [" << lo[d] << ", " << hi[d] << "] in direction " << d
            << ", the mesh [" << box.lower_bound(d) << ", " << box.upper_bound(d)
            << "], which is not periodic there: the data would be extrapolated";
          throw InputError(data->entry, s.str());
        }
    try
      {
        return std::make_shared<compare::MeshfreeFunction<dim>>(p, data->field, dim, box, periodic);
      }
    catch (const compare::DataError &e)
      {
        throw InputError(data->entry, e.what());
      }
  }

  template class PolarityFile<2>;
  template class PolarityFile<3>;
} // namespace topofem
