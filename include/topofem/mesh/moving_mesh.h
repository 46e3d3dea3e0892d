#pragma once
// Arbitrary Lagrangian–Eulerian mesh motion (subsection "Moving mesh" of a
// fluid model). The mesh is the reference triangulation displaced by a vector
// finite element field d (MappingQEulerian of the reference mapping's degree,
// the reference mapping's curved cells included):
// on prescribed boundaries d is an expression of the reference position X and
// t; free surfaces move with the fluid (x += dt v at their nodes, so w.n = v.n);
// every other boundary stays where it is. Inside, d is the harmonic (or linear
// elastic) extension of its boundary values, solved on the reference mesh, so the interior never
// accumulates distortion. Only scenes that list moving boundaries build it.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

namespace dealii
{
  template <int dim>
  class FunctionParser;
}

namespace topofem
{
  struct MovingMeshParameters
  {
    // Declares subsection "Moving mesh" inside the current subsection; a model
    // with its own time stepping leaves out End time, Time step, Output interval.
    static void
    declare_parameters(dealii::ParameterHandler &prm, bool with_time_stepping = true);
    // Reads it; `section` names the enclosing subsection for messages.
    // The expressions are checked for `dimension` (a bad one is an InputError now,
    // before anything is written).
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &section, unsigned int dimension,
                     bool with_time_stepping = true);

    bool
    enabled() const
    {
      return !prescribed.empty() || !free_surfaces.empty();
    }
    // "prescribed boundaries 1, free surfaces 0 with surface tension 1 (semi-implicit)"
    std::string
    description() const;
    // Why a moved mesh is no longer usable, naming the limit's entry; "" if it is.
    std::string
    degradation(double jacobian_ratio, double distortion) const;

    std::set<dealii::types::boundary_id> prescribed, free_surfaces;
    std::string  boundary_displacement = "0; 0; 0", initial_displacement = "0; 0; 0";
    bool         linear_elastic_extension = false; // else harmonic
    double       surface_tension        = 0;
    double       end_time               = 1;
    double       time_step              = 0.01;
    double       output_interval        = 0;
    double       minimum_jacobian_ratio = 0.1;
    double       maximum_distortion     = 10;
    unsigned int surface_mode           = 0;
    std::string  section;
  };

  template <int dim>
  class MovingMesh
  {
  public:
    using Vector      = dealii::TrilinosWrappers::MPI::Vector;
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

    MovingMesh(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
               const dealii::Mapping<dim>                              &reference_mapping,
               unsigned int                                             degree,
               const MovingMeshParameters                              &parameters);
    ~MovingMesh();

    // Distributes the displacement's DoFs and sets d at t = 0: the prescribed
    // boundaries' expression and the free surfaces' initial displacement, extended.
    void
    setup(double time = 0);

    // Around a change of the triangulation (refinement, coarsening): the
    // displacement is attached before and interpolated onto the new mesh after.
    void
    prepare_for_refinement();
    void
    finish_refinement();
    // Checkpoints: attach the displacement before the triangulation is saved
    // (before the model's own vectors), and restore it right after the
    // triangulation is loaded (first, in the same order).
    void
    prepare_for_serialization();
    void
    deserialize();

    // The current configuration (valid for the lifetime of this object, also
    // across mesh changes).
    const dealii::Mapping<dim> &
    mapping() const
    {
      return *eulerian;
    }

    // The mesh velocity at t: on free surfaces the fluid velocity (the first dim
    // components of the fluid's ghosted solution), on prescribed boundaries
    // d_t d, zero on fixed ones; extended harmonically inside when
    // `inside` (velocity() then holds it), else kept on the boundary only.
    void
    compute_velocity(double t, const dealii::DoFHandler<dim> &fluid_dofs, const BlockVector &fluid_solution,
                     bool inside);
    // Moves the mesh from t to t + dt: prescribed boundaries to their expression
    // at t + dt, free surfaces by dt times the velocity of compute_velocity(),
    // then extends d harmonically.
    void
    advance(double t, double dt);

    // The mesh velocity w (ghosted; compute_velocity with inside = true).
    const Vector &
    velocity() const
    {
      return ghosted_velocity;
    }
    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }

    struct Quality
    {
      // min over quadrature points of det J (current) / det J (reference)
      double minimum_jacobian_ratio = 1;
      // max over quadrature points of the condition number of the deformation
      // from the reference cell (1: cells only moved, scaled or turned)
      double maximum_distortion = 1;
      double volume                 = 0;
    };
    Quality
    quality() const;

    // Amplitudes of the free surfaces' mode n about the origin: 2D (a_n, b_n) of
    // r(theta) = R + sum a_n cos n theta + b_n sin n theta; 3D (a_n, 0) of the
    // axisymmetric r = R + sum a_n P_n(cos theta) (z the axis).
    std::pair<double, double>
    surface_mode(unsigned int n) const;

    // The displacement from the reference configuration (ghosted).
    const Vector &
    displacement() const
    {
      return ghosted_displacement;
    }

  private:
    // d (owned; made to satisfy the hanging-node constraints) and the mapping's shift.
    void
    set_displacement(Vector &displacement);
    // shift = d + curvature, for the mapping.
    void
    update_shift();
    // DoFs, vectors and the reference curvature on the current triangulation.
    void
    distribute();
    // The harmonic extension of the boundary values into `result` (ghosted).
    void
    extend(const std::map<dealii::types::global_dof_index, double> &boundary_values, Vector &result);
    // The values of the boundary nodes, by the kind of their boundary (a node
    // on two kinds takes prescribed before free before fixed; fixed ones get 0):
    // g -> (kind, value), kind 2 prescribed, 1 free, 0 fixed. The rules get the
    // node's DoF, its reference position, its index on the cell and its
    // component; with a fluid, fluid_at_support_points holds its velocity.
    using Rule = std::function<double(dealii::types::global_dof_index, const dealii::Point<dim> &, unsigned int,
                                      unsigned int)>;
    std::map<dealii::types::global_dof_index, std::pair<int, double>>
    boundary_values(const Rule &prescribed, const Rule &free, const dealii::DoFHandler<dim> *fluid_dofs = nullptr,
                    const BlockVector *fluid_solution = nullptr) const;
    // Extends the values and makes the mapping follow.
    void
    move_to(const std::map<dealii::types::global_dof_index, std::pair<int, double>> &values);

    const dealii::parallel::distributed::Triangulation<dim> &triangulation;
    const dealii::Mapping<dim>                              &reference_mapping;
    const MovingMeshParameters                              &parameters;
    dealii::FESystem<dim>                                    fe;
    dealii::DoFHandler<dim>                                  dof_handler;
    dealii::IndexSet                                         owned, relevant;
    Vector                                                   ghosted_displacement;
    // MappingQEulerian displaces the straight-sided (Q1) cells; its shift is
    // the reference mapping's curvature (support points of the reference
    // mapping minus their Q1 positions) plus the displacement.
    Vector curvature, shift;
    Vector ghosted_velocity;
    dealii::AffineConstraints<double> hanging; // the hanging-node constraints of the current mesh
    // The extension operator on the current mesh (boundary DoFs constrained) and its AMG.
    dealii::TrilinosWrappers::SparseMatrix                     extension_matrix;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> extension_preconditioner;
    // The fluid velocity at the free-surface nodes at the last compute_velocity().
    std::map<dealii::types::global_dof_index, double> free_surface_velocity;
    // The fluid velocity at the support points of the current cell (boundary_values).
    mutable std::vector<dealii::Vector<double>> fluid_at_support_points;
    std::unique_ptr<dealii::parallel::distributed::SolutionTransfer<dim, Vector>> transfer;
    std::unique_ptr<dealii::MappingQEulerian<dim, Vector>>   eulerian;
    std::unique_ptr<dealii::FunctionParser<dim>>             prescribed_displacement, initial_displacement;
  };
} // namespace topofem
