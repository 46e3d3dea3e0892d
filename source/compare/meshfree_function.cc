#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/rtree.h>

#include <topofem/compare/meshfree_function.h>

#include <cmath>

namespace topofem::compare
{
  template <int dim>
  struct MeshfreeFunction<dim>::Data
  {
    std::vector<double>                                     values; // per point (images included), n_components each
    unsigned int                                            n_components;
    unsigned int                                            n_neighbours;
    dealii::RTree<std::pair<dealii::Point<dim>, unsigned int>> tree;
  };

  namespace
  {
    // The complete monomials of degree <= 2 in z: 1, z_i, z_i z_j (i <= j).
    template <int dim>
    std::vector<double>
    quadratic_basis(const dealii::Tensor<1, dim> &z)
    {
      std::vector<double> q{1.0};
      for (int i = 0; i < dim; ++i)
        q.push_back(z[i]);
      for (int i = 0; i < dim; ++i)
        for (int j = i; j < dim; ++j)
          q.push_back(z[i] * z[j]);
      return q;
    }
  } // namespace

  template <int dim>
  MeshfreeFunction<dim>::MeshfreeFunction(const ParticleData             &frame,
                                          const std::string              &field,
                                          const unsigned int              n_components,
                                          const dealii::BoundingBox<dim> &box,
                                          const std::array<bool, dim>    &periodic,
                                          const unsigned int              n_neighbours)
    : dealii::Function<dim>(n_components)
    , data(std::make_unique<Data>())
  {
    const PointField &f = frame.field(field);
    if (f.n_components < n_components)
      throw DataError(frame.source + ": the field '" + field + "' has " + std::to_string(f.n_components) +
                      " components, not " + std::to_string(n_components));
    const unsigned int n_basis = (dim + 1) * (dim + 2) / 2;
    if (frame.size() < std::max(n_neighbours, n_basis))
      throw DataError(frame.source + ": " + std::to_string(frame.size()) + " particles are too few to interpolate");
    data->n_components = n_components;
    data->n_neighbours = std::max(n_neighbours, n_basis);

    // Every particle and, along periodic directions, its images one period away.
    std::vector<dealii::Tensor<1, dim>> shifts(1);
    for (int d = 0; d < dim; ++d)
      if (periodic[d])
        {
          const std::vector<dealii::Tensor<1, dim>> before = shifts;
          for (const double s : {-1.0, 1.0})
            for (auto t : before)
              {
                t[d] += s * box.side_length(d);
                shifts.push_back(t);
              }
        }
    std::vector<std::pair<dealii::Point<dim>, unsigned int>> leaves;
    for (const auto &shift : shifts)
      for (std::size_t i = 0; i < frame.size(); ++i)
        {
          dealii::Point<dim> x;
          for (int d = 0; d < dim; ++d)
            x[d] = frame.points[i][d];
          leaves.emplace_back(x + shift, leaves.size());
          for (unsigned int c = 0; c < n_components; ++c)
            data->values.push_back(f(i, c));
        }
    data->tree = dealii::pack_rtree(leaves);
  }

  template <int dim>
  MeshfreeFunction<dim>::~MeshfreeFunction() = default;

  template <int dim>
  void
  MeshfreeFunction<dim>::vector_value(const dealii::Point<dim> &x, dealii::Vector<double> &values) const
  {
    std::vector<std::pair<dealii::Point<dim>, unsigned int>> near;
    data->tree.query(boost::geometry::index::nearest(x, data->n_neighbours), std::back_inserter(near));
    double h = 0;
    for (const auto &[p, i] : near)
      h = std::max(h, p.distance(x));
    h = std::max(h, 1e-300);

    // Weighted least squares in the scaled, centred monomials: the constant
    // coefficient is the value at x.
    const unsigned int         n_basis = (dim + 1) * (dim + 2) / 2;
    dealii::FullMatrix<double> A(n_basis, n_basis);
    dealii::FullMatrix<double> b(n_basis, data->n_components);
    for (const auto &[p, i] : near)
      {
        const dealii::Tensor<1, dim> z = (p - x) / h;
        const double                 w = std::exp(-z.norm_square());
        const std::vector<double>    q = quadratic_basis<dim>(z);
        for (unsigned int r = 0; r < n_basis; ++r)
          {
            for (unsigned int s = 0; s < n_basis; ++s)
              A(r, s) += w * q[r] * q[s];
            for (unsigned int c = 0; c < data->n_components; ++c)
              b(r, c) += w * q[r] * data->values[i * data->n_components + c];
          }
      }
    A.gauss_jordan();
    for (unsigned int c = 0; c < data->n_components; ++c)
      {
        values[c] = 0;
        for (unsigned int s = 0; s < n_basis; ++s)
          values[c] += A(0, s) * b(s, c);
      }
  }

  template <int dim>
  double
  MeshfreeFunction<dim>::value(const dealii::Point<dim> &x, const unsigned int component) const
  {
    dealii::Vector<double> v(data->n_components);
    vector_value(x, v);
    return v[component];
  }

  template class MeshfreeFunction<2>;
  template class MeshfreeFunction<3>;
} // namespace topofem::compare
