// Benchmark (label "benchmark"): explicit Euler, adaptive Dormand–Prince and
// the linearly implicit Rosenbrock ROS2 (in the fixed and in the rotating
// frame, steps cut at the frames or frames interpolated) for the organoid case
// (prm/organoid_rotation.prm without noise, relaxed start, T1 on; run in
// tests/vertex_model/organoid_run.h) to t = 200, Omega_z sampled every
// FRAME (argument 1, default 10). Reference: Dormand–Prince with tolerance
// 1e-9. For each run: the largest relative deviation of Omega_z(t) from the
// reference, steps, force evaluations, the wall time of the integration
// (steps, noise, T1; no frame analysis or output) and of the whole dynamics.
// Prints a table for doc/vertex_model.md.

#include "../../tests/vertex_model/organoid_run.h"

#include <iomanip>
#include <iostream>

using namespace vm_test;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double frame = argc > 1 ? std::atof(argv[1]) : 10.0;
  const double end   = 200;
  auto run = [&](const std::string &stepping) { return run_organoid(stepping, end, frame, "topofem_vm_integrators"); };
  const OrganoidRun ref = run("  set Integrator = Dormand-Prince\n  set Tolerance = 1e-9\n  set Time step = 0.01\n");
  std::ostringstream table;
  table << "Omega_z sampled every " << frame << " to t = " << end << "; reference Dormand-Prince tol 1e-9 ("
        << ref.steps << " steps, " << ref.integration << " s)\n\n"
        << "| integrator | setting | steps | force evaluations | factorisations | integration CPU s | integration wall s | dynamics wall s (frames included) | max rel. deviation of Omega_z |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
  // The CPU time of a run is the least of five (the machine is shared).
  auto row = [&](const std::string &name, const std::string &setting, const std::string &stepping) {
    try
      {
        OrganoidRun r = run(stepping);
        for (int repeat = 0; repeat < 4; ++repeat)
          {
            const OrganoidRun again = run(stepping);
            r.integration_cpu       = std::min(r.integration_cpu, again.integration_cpu);
            r.integration           = std::min(r.integration, again.integration);
            r.wall                  = std::min(r.wall, again.wall);
          }
        table << "| " << name << " | " << setting << " | " << r.steps << " | " << r.evaluations << " | "
              << r.factorisations << " | " << std::setprecision(3) << r.integration_cpu << " | " << r.integration << " | " << r.wall << " | " << omega_deviation(r, ref)
              << " |\n";
      }
    catch (const std::exception &e)
      {
        table << "| " << name << " | " << setting << " | failed: " << std::string(e.what()).substr(0, 70)
              << " | | | | | | |\n";
      }
  };
  for (const double dt : {0.9, 0.8, 0.4, 0.2})
    row("explicit Euler", "dt = " + std::to_string(dt).substr(0, 4),
        "  set Integrator = explicit Euler\n  set Time step = " + std::to_string(dt) + "\n");
  for (const double tol : {1e-2, 1e-3})
    row("Dormand-Prince", "tol = " + std::to_string(tol).substr(0, 5),
        "  set Integrator = Dormand-Prince\n  set Time step = 0.1\n  set Tolerance = " + std::to_string(tol) + "\n");
  for (const bool rotating : {false, true})
    for (const bool dense : {false, true})
      for (const double tol : {1.0, 3e-1, 1e-1, 3e-2, 1e-2, 1e-3})
        row(std::string("Rosenbrock, ") + (rotating ? "rotating frame" : "fixed frame") +
              (dense ? ", frames interpolated" : ""),
            "tol = " + std::to_string(tol).substr(0, 5),
            "  set Integrator = Rosenbrock\n  set Time step = 1\n  set Maximum time step = 1000\n"
            "  set Rotating frame = " + std::string(rotating ? "true" : "false") +
              "\n  set Interpolate frames = " + std::string(dense ? "true" : "false") +
              "\n  set Tolerance = " + std::to_string(tol) + "\n");
  std::cout << '\n' << table.str();
  return 0;
}
