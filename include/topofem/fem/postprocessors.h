#pragma once
// Derived fields of a vector FE field for DataOut: vorticity (the scalar curl
// in 2D, the curl vector in 3D), strain rate (symmetric gradient, as a tensor)
// and magnitude. Each reads the first dim components of its input.
#include <deal.II/numerics/data_postprocessor.h>

#include <string>

namespace topofem
{
  template <int dim>
  class Vorticity : public dealii::DataPostprocessor<dim>
  {
  public:
    void
    evaluate_vector_field(const dealii::DataPostprocessorInputs::Vector<dim> &in,
                          std::vector<dealii::Vector<double>>                &out) const override
    {
      for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
        {
          const auto &g = in.solution_gradients[q];
          if (dim == 2)
            out[q](0) = g[1][0] - g[0][1];
          else
            for (unsigned int d = 0; d < 3; ++d)
              out[q](d) = g[(d + 2) % 3][(d + 1) % 3] - g[(d + 1) % 3][(d + 2) % 3];
        }
    }
    std::vector<std::string>
    get_names() const override
    {
      return std::vector<std::string>(dim == 2 ? 1 : dim, "vorticity");
    }
    std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
    get_data_component_interpretation() const override
    {
      return std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>(
        dim == 2 ? 1 : dim,
        dim == 2 ? dealii::DataComponentInterpretation::component_is_scalar
                 : dealii::DataComponentInterpretation::component_is_part_of_vector);
    }
    dealii::UpdateFlags
    get_needed_update_flags() const override
    {
      return dealii::update_gradients;
    }
  };

  template <int dim>
  class StrainRate : public dealii::DataPostprocessorTensor<dim>
  {
  public:
    StrainRate()
      : dealii::DataPostprocessorTensor<dim>("strain_rate", dealii::update_gradients)
    {}
    void
    evaluate_vector_field(const dealii::DataPostprocessorInputs::Vector<dim> &in,
                          std::vector<dealii::Vector<double>>                &out) const override
    {
      for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = 0; b < dim; ++b)
            out[q](dealii::Tensor<2, dim>::component_to_unrolled_index(dealii::TableIndices<2>(a, b))) =
              0.5 * (in.solution_gradients[q][a][b] + in.solution_gradients[q][b][a]);
    }
  };

  template <int dim>
  class VectorMagnitude : public dealii::DataPostprocessorScalar<dim>
  {
  public:
    explicit VectorMagnitude(const std::string &name)
      : dealii::DataPostprocessorScalar<dim>(name, dealii::update_values)
    {}
    void
    evaluate_vector_field(const dealii::DataPostprocessorInputs::Vector<dim> &in,
                          std::vector<dealii::Vector<double>>                &out) const override
    {
      for (unsigned int q = 0; q < in.solution_values.size(); ++q)
        {
          double s = 0;
          for (unsigned int d = 0; d < dim; ++d)
            s += in.solution_values[q](d) * in.solution_values[q](d);
          out[q](0) = std::sqrt(s);
        }
    }
  };
} // namespace topofem
