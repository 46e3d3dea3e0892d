#include <topofem/core/checkpoint.h>
#include <topofem/fem/field_output.h>
#include <topofem/mesh/moving_mesh.h>
#include <topofem/stokes/exact_solution.h>
#include <topofem/stokes/stokes_model.h>
#include <topofem/stokes/stokes_solver.h>

namespace topofem
{
  using namespace dealii;

  void
  declare_stokes_parameters(ParameterHandler &prm)
  {
    Mesh<2>::declare_parameters(prm);
    Mesh<3>::declare_parameters(prm); // same entries; 3D-only sources join the pattern
    VelocityBoundaryConditions<2>::declare_parameters(prm);
    FieldOutput<2>::declare_parameters(prm, "velocity, pressure, vorticity, partition", "velocity, pressure");

    prm.enter_subsection("Stokes");
    prm.declare_entry("Velocity degree", "2", Patterns::Integer(2, 6),
                      "Degree k+1 of the Taylor-Hood pair Q(k+1)/Q(k).");
    prm.declare_entry("Viscosity", "1", Patterns::Anything(),
                      "Viscosity eta: an expression in x, y, (z,) t.");
    prm.declare_entry("Body force", "0; 0; 0", Patterns::Anything(),
                      "Body force f: 'Dimension' expressions in x, y, (z,) t separated by ';'.");
    prm.declare_entry("Anisotropic viscosity", "0", Patterns::Anything(),
                      "Coefficient c of the anisotropic viscous stress c (q : eps(u)) q, with "
                      "q = d d - |d|^2 I/dim the order tensor of the 'Director' d (the active "
                      "fluid's gamma nu^2 term at a frozen polarity): an expression in x, y, (z,) t. "
                      "0 leaves the term out.");
    prm.declare_entry("Director", "1; 0; 0", Patterns::Anything(),
                      "Director field d for the anisotropic viscosity: 'Dimension' expressions.");
    StokesSolverParameters::declare_parameters(prm);
    MovingMeshParameters::declare_parameters(prm);
    // Checkpoints of the moving-mesh time loop (the only Stokes run with one).
    CheckpointParameters::declare_parameters(prm, "the end time and the output interval of 'Moving mesh', the "
                                                  "output and the checkpoint settings");

    prm.enter_subsection("Mesh refinement");
    prm.declare_entry("Cycles", "1", Patterns::Integer(1, 30),
                      "Number of solves; the mesh is refined between two cycles.");
    prm.declare_entry("Strategy", "global", Patterns::Selection("global|adaptive"),
                      "'global': refine every cell; 'adaptive': refine the cells with the "
                      "largest Kelly indicators of the velocity.");
    prm.declare_entry("Refine fraction", "0.3", Patterns::Double(0, 1),
                      "Adaptive: fraction of cells refined per cycle.");
    prm.declare_entry("Coarsen fraction", "0.0", Patterns::Double(0, 1),
                      "Adaptive: fraction of cells coarsened per cycle.");
    prm.declare_entry("Minimum level", "0", Patterns::Integer(0), "No cell is coarsened below this level.");
    prm.declare_entry("Maximum level", "12", Patterns::Integer(0), "No cell is refined beyond this level.");
    prm.declare_entry("Refine every", "0", Patterns::Integer(0),
                      "Moving-mesh runs: adapt the mesh every N time steps with the Strategy, fractions and levels "
                      "above (the displacement and the flow are carried over, and the flow is solved again on the "
                      "new mesh); 0: one mesh for the whole run.");
    prm.leave_subsection();

    prm.enter_subsection("Convergence study");
    prm.declare_entry("Exact solution", "none", Patterns::Selection("none|expressions" + exact_solution_names()),
                      "An exact solution to measure the errors against each cycle. A named one "
                      "also supplies the body force and the data on prescribed-velocity and "
                      "traction boundaries; with 'expressions' give the velocity and pressure "
                      "below and the body force in 'Body force'.");
    prm.declare_entry("Exact boundary data", "true", Patterns::Bool(),
                      "true: a named exact solution supplies the body force and the boundary "
                      "data; false: they come from 'Body force' and the boundary conditions, and "
                      "the exact solution only measures the error (e.g. to see the geometry "
                      "error of a straight-sided mapping).");
    prm.declare_entry("Exact velocity", "0; 0; 0", Patterns::Anything(),
                      "'expressions': exact velocity, 'Dimension' expressions in x, y, (z,) t.");
    prm.declare_entry("Exact pressure", "0", Patterns::Anything(),
                      "'expressions': exact pressure, an expression in x, y, (z,) t.");
    prm.leave_subsection();
    prm.leave_subsection();
  }
} // namespace topofem

TOPOFEM_REGISTER_MODEL(
  "Stokes",
  "steady Stokes flow with Taylor-Hood elements in cycles of global or adaptive refinement; "
  "with an exact solution it is a convergence study.",
  [](unsigned int dim) {
    return dim == 2 ? topofem::create_stokes_model<2>() : topofem::create_stokes_model<3>();
  },
  &topofem::declare_stokes_parameters)
