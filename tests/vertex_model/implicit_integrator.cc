// The linearly implicit Rosenbrock integrator (integrators.h):
// 1. a single hexagon relaxing (the stiff area mode alone): the area
//    deviation decays at sqrt(3) K A0 / xi (verification.md §C), 0.5 %;
// 2. the organoid case (random200v1, noise off): Omega_z(t) every 10 time
//    units to t = 200 within 1 % of a tight reference (Dormand–Prince,
//    tolerance 1e-9), with the torque identity xi sum X x v = sum X x f at
//    every step (residual < 1e-12) and fewer force evaluations than steps of
//    explicit Euler at the TopoSPAM step 0.2 would take;
// 3. the same with the frames interpolated (dense output, steps not cut at
//    the frames): the same frame times, Omega_z within 1 %, fewer steps than
//    the 20 frame intervals would allow;
// 4. the rotating frame (the default) at tolerance 1: the organoid turns
//    steadily by 0.6 rad in 200 time units, which the frame takes exactly,
//    so the error never limits the step: the run takes the fewest steps the
//    controller's growth cap (5x per step from the initial 1) allows, 5
//    (1 + 5 + 25 + 125 < 200), with Omega_z within 1 %; the same steps in the
//    fixed frame miss 1 % (the rotation's own error), which shows the check
//    can fail;
// 5. a tissue with negative bond tension (Lambda = -0.75, Gamma = 0.1) under
//    traction 0.1, through T1s: the Gauss–Newton matrix leaves negative
//    tensions out, so every factorisation succeeds, also of the networks the
//    T1s make (an indefinite matrix would be refused), with the torque
//    identity at every step.

#include "check.h"
#include "organoid_run.h"

#include <algorithm>
#include <iomanip>

using namespace vm_test;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(6);

  std::cout << "Single hexagon, Rosenbrock (tolerance 1e-10):\n";
  {
    const Columns c = run_scene("subsection Vertex model\n"
                                " subsection Initial tissue\n  set Source = regular polygon\n"
                                "  set Polygon sides = 6\n  set Area ratio = 1.001\n end\n"
                                " subsection Mechanics\n  set Area stiffness = 2\n  set Preferred area = 1.5\n"
                                "  set Bond tension = 0\n  set Friction = 2.5\n  set Sphere constraint = false\n end\n"
                                " subsection Polarity\n  set Dynamic = false\n end\n"
                                " subsection T1 transitions\n  set Enable = false\n end\n"
                                " subsection Time stepping\n  set Integrator = Rosenbrock\n  set Time step = 0.01\n"
                                "  set Tolerance = 1e-10\n  set Maximum time step = 0.1\n  set End time = 4\n end\n"
                                " subsection Output\n  set Frame interval = 0.1\n  set Write frames = false\n"
                                "  set Plots = false\n end\nend\n",
                                "topofem_vm_rosenbrock_hexagon");
    // Least-squares slope of ln(deviation) over t.
    const std::vector<double> &t = c.at("time"), &d = c.at("rms area deviation");
    double st = 0, sy = 0, stt = 0, sty = 0, n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (d[i] > 0)
        {
          const double y = std::log(d[i]);
          st += t[i], sy += y, stt += t[i] * t[i], sty += t[i] * y, n += 1;
        }
    const double slope = (n * sty - st * sy) / (n * stt - st * st);
    check_relative("decay rate of the area deviation", -slope, std::sqrt(3.0) * 2 * 1.5 / 2.5, 0.005);
  }

  std::cout << "Organoid (random200v1, noise off) to t = 200, Omega_z every 10:\n";
  const OrganoidRun ref = run_organoid("  set Integrator = Dormand-Prince\n  set Tolerance = 1e-9\n  set Time step = 0.01\n",
                                       200, 10, "topofem_vm_rosenbrock_reference");
  const OrganoidRun ros = run_organoid("  set Integrator = Rosenbrock\n  set Tolerance = 1e-2\n  set Time step = 0.1\n"
                                       "  set Maximum time step = 1000\n",
                                       200, 10, "topofem_vm_rosenbrock");
  std::cout << "    reference: " << ref.steps << " steps; Rosenbrock: " << ros.steps << " steps, "
            << ros.evaluations << " force evaluations\n";
  check("same frames", ref.omega.size() == 21 && ros.omega.size() == 21,
        std::to_string(ref.omega.size()) + " and " + std::to_string(ros.omega.size()) + " frames");
  check_close("max |Omega_z / Omega_z,ref - 1|", omega_deviation(ros, ref), 0, 0.01);
  check_close("largest torque-identity residual", *std::max_element(ros.torque_residual.begin(), ros.torque_residual.end()),
              0, 1e-12);
  check("fewer force evaluations than explicit Euler steps at dt = 0.2 (1000)", ros.evaluations < 1000,
        std::to_string(ros.evaluations));

  std::cout << "The same with frames interpolated (dense output), tolerance 0.03:\n";
  const OrganoidRun dense = run_organoid("  set Integrator = Rosenbrock\n  set Tolerance = 3e-2\n  set Time step = 1\n"
                                         "  set Maximum time step = 1000\n  set Interpolate frames = true\n",
                                         200, 10, "topofem_vm_rosenbrock_dense");
  std::cout << "    " << dense.steps << " steps, " << dense.evaluations << " force evaluations\n";
  bool same_times = dense.times.size() == ref.times.size();
  for (std::size_t i = 0; same_times && i < ref.times.size(); ++i)
    same_times = std::abs(dense.times[i] - ref.times[i]) < 1e-9;
  check("frames at the same times", same_times, std::to_string(dense.times.size()) + " frames");
  check_close("max |Omega_z / Omega_z,ref - 1| (dense output)", omega_deviation(dense, ref), 0, 0.01);
  check("fewer steps than frame intervals (20): steps not cut at the frames", dense.steps < 20,
        std::to_string(static_cast<int>(dense.steps)) + " steps");

  std::cout << "Rotating against fixed frame, frames interpolated, tolerance 1:\n";
  auto loose = [&](const bool rotating, const std::string &directory) {
    return run_organoid("  set Integrator = Rosenbrock\n  set Tolerance = 1\n  set Time step = 1\n"
                        "  set Maximum time step = 1000\n  set Interpolate frames = true\n"
                        "  set Rotating frame = " +
                          std::string(rotating ? "true" : "false") + "\n",
                        200, 10, directory);
  };
  const OrganoidRun rotating = loose(true, "topofem_vm_rosenbrock_rotating"),
                    fixed    = loose(false, "topofem_vm_rosenbrock_fixed");
  std::cout << "    rotating frame: " << rotating.steps << " steps, " << rotating.factorisations
            << " factorisations; fixed frame: " << fixed.steps << " steps\n";
  // The fewest steps from h = 1 growing 5x per step to t = 200.
  int fewest = 0;
  for (double t = 0, h = 1; t < 200 - 1e-9; t += h, h *= 5)
    ++fewest;
  check("the fewest steps the growth cap allows (" + std::to_string(fewest) + ") in the rotating frame",
        rotating.steps == fewest, std::to_string(static_cast<int>(rotating.steps)) + " steps");
  check_close("max |Omega_z / Omega_z,ref - 1| (rotating frame)", omega_deviation(rotating, ref), 0, 0.01);
  check_close("largest torque-identity residual (rotating frame)",
              *std::max_element(rotating.torque_residual.begin(), rotating.torque_residual.end()), 0, 1e-12);
  check("the fixed frame misses 1 % at this tolerance", omega_deviation(fixed, ref) > 0.01,
        std::to_string(omega_deviation(fixed, ref)));

  std::cout << "Soft tissue, negative bond tension, traction 0.1, to t = 100:\n";
  {
    const Columns c = run_scene(
      "subsection Vertex model\n subsection Initial tissue\n  set Source = TopoSPAM file\n  set File name = " +
        std::string(TOPOFEM_SOURCE_DIR) +
        "/../shared/reference/topospam/vertex_model/input_files/random/200/random200v1.txt\n end\n"
        " subsection Mechanics\n  set Perimeter stiffness = 0.1\n  set Bond tension = -0.75\n end\n"
        " subsection Activity\n  set Traction = 0.1\n end\n"
        " subsection Polarity\n  set Initial polarity = axisymmetric\n  set Alignment rate = 0.005\n end\n"
        " subsection Time stepping\n  set Integrator = Rosenbrock\n  set Tolerance = 1e-2\n  set Time step = 0.1\n"
        "  set Maximum time step = 50\n  set End time = 100\n end\n"
        " subsection Output\n  set Frame interval = 10\n  set Write frames = false\n  set Plots = false\n end\nend\n",
      "topofem_vm_rosenbrock_soft");
    const std::vector<double> &t = c.at("time"), &t1 = c.at("T1 total"), &residual = c.at("max torque residual"),
                              &factorisations = c.at("factorisations");
    check("reaches t = 100", !t.empty() && std::abs(t.back() - 100) < 1e-9, std::to_string(t.empty() ? 0. : t.back()));
    check("T1s change the network, and the new networks are factorised",
          !t1.empty() && t1.back() > 0 && factorisations.back() > 1,
          std::to_string(t1.empty() ? 0. : t1.back()) + " T1s, " +
            std::to_string(factorisations.empty() ? 0. : factorisations.back()) + " factorisations");
    check_close("largest torque-identity residual (soft tissue)", *std::max_element(residual.begin(), residual.end()),
                0, 1e-12);
  }
  return result();
}
