// The run of the spring-lattice model and its output.
#include <topofem/core/atomic_file.h>
#include <topofem/core/progress.h>
#include <topofem/core/run_context.h>
#include <topofem/core/time_series.h>
#include <topofem/spring_lattice/checkpoint.h>
#include <topofem/spring_lattice/curvature.h>
#include <topofem/spring_lattice/model.h>
#include <topofem/spring_lattice/vtk_output.h>

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace topofem::spring_lattice
{
  namespace
  {
    Field
    scalar_field(const std::string &name, const std::vector<double> &v)
    {
      return {name, 1, v};
    }

    Field
    vector_field(const std::string &name, const std::vector<Vec3> &v)
    {
      Field f{name, 3, {}};
      for (const auto &p : v)
        for (unsigned int d = 0; d < 3; ++d)
          f.values.push_back(p[d]);
      return f;
    }

    // Nodes and springs with per-node lambda, frame, layer and displacement
    // and per-spring strain l/l0 - 1, rest length and type.
    PolyData
    lattice_polydata(const Lattice &lattice, const std::vector<Vec3> &x,
                     const SpringLatticeModel::Deformation &d, const Curvatures *curvature)
    {
      PolyData out;
      out.points = x;
      for (const Spring &s : lattice.springs)
        out.lines.push_back({{s.i, s.j}});
      std::vector<double> layer, K, H;
      std::vector<Vec3>   disp, p, stretch;
      Field               lambda{"lambda", 9, {}};
      for (unsigned int i = 0; i < lattice.n_nodes(); ++i)
        {
          layer.push_back(lattice.layer[i]);
          disp.push_back(x[i] - lattice.reference[i]);
          p.push_back(d.frames[i].p);
          stretch.push_back(Vec3{{d.stretches[i][0], d.stretches[i][1], d.stretches[i][2]}});
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              lambda.values.push_back(d.lambda[i][a][b]);
          if (curvature)
            {
              K.push_back(curvature->gaussian[i % lattice.n_surface]);
              H.push_back(curvature->mean[i % lattice.n_surface]);
            }
        }
      out.point_fields = {scalar_field("layer", layer), vector_field("displacement", disp),
                          vector_field("director", p), vector_field("stretches (lp ln lt)", stretch),
                          lambda};
      if (curvature)
        {
          out.point_fields.push_back(scalar_field("gaussian curvature (mid-surface)", K));
          out.point_fields.push_back(scalar_field("mean curvature (mid-surface)", H));
        }
      std::vector<double> strain, rest, type;
      for (const Spring &s : lattice.springs)
        {
          strain.push_back((x[s.j] - x[s.i]).norm() / s.rest_length - 1.);
          rest.push_back(s.rest_length);
          type.push_back(static_cast<int>(s.type));
        }
      out.cell_fields = {scalar_field("strain", strain), scalar_field("rest length", rest),
                         scalar_field("type (0 in-plane, 1 vertical, 2 diagonal)", type)};
      return out;
    }

    PolyData
    mid_surface_polydata(const Lattice &lattice, const std::vector<Vec3> &mid, const Curvatures &c,
                         const std::vector<bool> &interior)
    {
      PolyData out;
      out.points = mid;
      out.polys  = lattice.triangles;
      std::vector<double> in;
      for (bool b : interior)
        in.push_back(b ? 1. : 0.);
      out.point_fields = {scalar_field("gaussian curvature", c.gaussian), scalar_field("mean curvature", c.mean),
                          scalar_field("k1", c.k1), scalar_field("k2", c.k2),
                          scalar_field("interior", in), vector_field("normal", c.normal)};
      return out;
    }

    const char *plot_script = R"py(# Draws convergence.png from convergence.csv (written by TopoFEM).
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open("convergence.csv")))
it = [int(r["iteration"]) for r in rows]
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
e = [float(r["energy"]) for r in rows]
e_min = min(e)
floor = max(abs(e_min) * 1e-16, 1e-300)  # round-off of E
if len(e) > 1:
    ax[0].semilogy(it[:-1], [max(v - e_min, floor) for v in e[:-1]])
ax[0].set_xlabel("iteration"); ax[0].set_ylabel("E - E_min")
ax[1].semilogy(it, [float(r["max force"]) for r in rows])
ax[1].set_xlabel("iteration"); ax[1].set_ylabel("max nodal force")
fig.suptitle("spring lattice relaxation (%s)" % (sys.argv[1] if len(sys.argv) > 1 else ""))
fig.tight_layout(); fig.savefig("convergence.png", dpi=100)
)py";
  } // namespace

  void
  SpringLatticeModel::run(RunContext &context)
  {
    std::ostream &log = context.log();
    log << "Spring lattice: " << lattice.n_surface << " nodes per layer, " << lattice.n_layers
        << " layer(s), " << lattice.springs.size() << " springs, " << lattice.triangles.size()
        << " triangles per layer\n  relaxer '" << relaxer_name << "'" << std::endl;

    std::vector<double> x = flatten(initial_positions(lattice));
    const bool          root = context.is_root();
    TimeSeriesIndex     series(context.output_path("relaxation.pvd"));
    unsigned int        frame = 0, total_iterations = 0;
    const auto          write_frame = [&](double time, const std::vector<double> &y) {
      if (!root)
        return;
      const std::string name = "relaxation/frame_" + std::to_string(10000 + frame++).substr(1) + ".vtp";
      write_vtp(context.output_path(name), lattice_polydata(lattice, unflatten(y), deformation, nullptr));
      series.add_frame(time, name);
    };
    // Stages: one for purely elastic springs; with intrinsic viscosity the rest
    // lengths relax towards the current lengths between force-balanced stages.
    const unsigned int n_stages =
      relaxation_time > 0. ? 1 + static_cast<unsigned int>(std::ceil(end_time / stage_time_step - 1e-9)) : 1;
    std::vector<IterationRecord> history;
    RelaxationResult             result;
    unsigned int                 first_stage = 0;
    LatticeCheckpoint            resumed;
    if (resume_from)
      {
        resumed = read_checkpoint(*resume_from);
        if (resumed.rest_lengths.size() != lattice.springs.size() || resumed.stage >= n_stages)
          throw std::runtime_error("the checkpoint " + resume_from->string() + " does not fit this lattice");
        first_stage      = resumed.stage;
        total_iterations = resumed.total_iterations;
        history          = resumed.history;
        for (std::size_t s = 0; s < lattice.springs.size(); ++s)
          lattice.springs[s].rest_length = resumed.rest_lengths[s];
        series.restore(resumed.frames);
        frame = resumed.frames.size();
        std::istringstream statistics(resumed.statistics);
        context.statistics().restore(statistics);
        log << "  resumed from the checkpoint " << resume_from->string() << " at stage " << first_stage
            << ", iteration " << resumed.relaxation.result.iterations << std::endl;
      }
    else
      {
        if (root)
          write_vtp(context.output_path("lattice_reference.vtp"),
                    lattice_polydata(lattice, lattice.reference, deformation, nullptr));
        write_frame(0., x);
      }

    // Checkpoints between relaxer iterations: every N iterations (counted over
    // all stages), every T wall seconds, and at the end of the last stage.
    using Clock                  = std::chrono::steady_clock;
    Clock::time_point last_write = Clock::now();
    const auto checkpoint_due = [&](const unsigned int stage, const unsigned int k, const bool done) {
      const CheckpointParameters &c = checkpoint_parameters;
      if (!c.enabled())
        return false;
      if (done)
        return stage + 1 == n_stages;
      return c.due(total_iterations + k, std::chrono::duration<double>(Clock::now() - last_write).count(),
                   context.communicator());
    };
    const auto write_checkpoint_of = [&](const unsigned int stage, const RelaxationState &state) {
      const unsigned int iteration = total_iterations + state.result.iterations;
      // A failed write publishes nothing and keeps the last complete checkpoint.
      checkpoint::write(context.output_directory(), iteration, context.communicator(),
                        [&](const std::filesystem::path &directory) {
                          if (!root)
                            return;
                          LatticeCheckpoint c{stage, total_iterations, {}, history, state, series.frames(), {}};
                          for (const Spring &s : lattice.springs)
                            c.rest_lengths.push_back(s.rest_length);
                          std::ostringstream statistics;
                          context.statistics().save(statistics);
                          c.statistics = statistics.str();
                          write_checkpoint(directory, c);
                          write_fingerprint(directory / "parameters.txt", fingerprint);
                        });
      last_write = Clock::now();
    };

    for (unsigned int stage = first_stage; stage < n_stages; ++stage)
      {
        const double time = stage * stage_time_step;
        const bool   resumes_this_stage = resume_from && stage == first_stage;
        if (stage > 0 && !resumes_this_stage)
          {
            const double f = 1. - std::exp(-stage_time_step / relaxation_time);
            for (Spring &s : lattice.springs)
              {
                const double l = (Vec3{{x[3 * s.j], x[3 * s.j + 1], x[3 * s.j + 2]}} -
                                  Vec3{{x[3 * s.i], x[3 * s.i + 1], x[3 * s.i + 2]}})
                                   .norm();
                s.rest_length += f * (l - s.rest_length);
              }
          }
        SpringEnergy  energy(lattice, pin_rigid_modes);
        StoppingRules stage_rules = rules;
        stage_rules.frame_interval = frame_interval;
        // Frame times: the physical time of dynamics (overdamped: k dt),
        // otherwise the iteration number; with remodelling stages the stage time.
        const double dt_iteration = relaxer_->time_per_iteration();
        const auto   frame_time   = [&](unsigned int k) {
          return n_stages > 1 ? time : dt_iteration > 0. ? dt_iteration * (total_iterations + k) :
                                                             double(total_iterations + k);
        };
        stage_rules.on_frame = [&](unsigned int k, const std::vector<double> &y) {
          if (k > 0)
            write_frame(frame_time(k), y);
        };
        stage_rules.checkpoint_due = [&](unsigned int k, bool done) { return checkpoint_due(stage, k, done); };
        stage_rules.on_checkpoint  = [&](const RelaxationState &state) { write_checkpoint_of(stage, state); };
        if (resumes_this_stage)
          stage_rules.resume = &resumed.relaxation;
        result = relaxer_->minimize(energy, x, stage_rules);
        for (auto r : result.history)
          {
            r.iteration += total_iterations;
            history.push_back(r);
          }
        total_iterations += result.iterations;
        log << "  stage " << stage << (n_stages > 1 ? " (t = " + std::to_string(time) + ")" : "")
            << ": " << result.iterations << " iterations, " << result.evaluations
            << " energy evaluations, " << format_duration(result.seconds) << "; energy "
            << result.energy << ", max force " << result.max_force << " (" << result.reason << ")"
            << std::endl;
        if (result.diverged)
          throw std::runtime_error("the relaxation of stage " + std::to_string(stage) + " diverged after " +
                                   std::to_string(result.iterations) + " iterations (" + result.reason +
                                   "); no relaxed shape is written. The explicit relaxers (overdamped, "
                                   "kelvin-voigt) need a time step below the stability limit of the stiffest "
                                   "spring; lbfgs, gradient descent and fire adapt their steps.");

        // Curvature of the mid-surface.
        const auto positions = unflatten(x);
        const auto mid       = mid_surface(lattice, positions);
        const auto curv      = compute_curvatures(mid, lattice.triangles);
        const auto interior  = interior_vertices(lattice.triangles, lattice.n_surface, 2);
        double     k_sum = 0., h_sum = 0., a_sum = 0.;
        for (unsigned int i = 0; i < lattice.n_surface; ++i)
          if (interior[i])
            k_sum += curv.gaussian[i] * curv.area[i], h_sum += curv.mean[i] * curv.area[i],
              a_sum += curv.area[i];
        log << "  relaxed mid-surface, interior (2 edges from the rim): mean K "
            << (a_sum > 0 ? k_sum / a_sum : 0.) << ", mean H " << (a_sum > 0 ? h_sum / a_sum : 0.)
            << std::endl;
        auto &stats = context.statistics();
        stats.add("stage", stage);
        stats.add("time", time);
        stats.add("iterations", result.iterations);
        stats.add("energy evaluations", result.evaluations);
        stats.add("relaxer seconds", result.seconds);
        stats.add("energy", result.energy);
        stats.add("max force", result.max_force);
        stats.add("converged", result.converged ? 1 : 0);
        stats.add("interior mean gaussian curvature", a_sum > 0 ? k_sum / a_sum : 0.);
        stats.add("interior mean mean curvature", a_sum > 0 ? h_sum / a_sum : 0.);
        stats.end_row();

        if (stage + 1 == n_stages && root)
          {
            write_frame(n_stages > 1 ? time :
                        relaxer_->time_per_iteration() > 0. ? relaxer_->time_per_iteration() * total_iterations :
                                                              double(total_iterations),
                        x);
            write_vtp(context.output_path("lattice_relaxed.vtp"),
                      lattice_polydata(lattice, positions, deformation, &curv));
            write_vtp(context.output_path("mid_surface.vtp"),
                      mid_surface_polydata(lattice, mid, curv, interior));
            write_file_atomically(context.output_path("nodes_relaxed.csv"), [&](std::ostream &out) {
              out << "id,x,y,z,layer,x_ref,y_ref,z_ref,K_mid,H_mid,interior\n" << std::setprecision(12);
              for (unsigned int i = 0; i < lattice.n_nodes(); ++i)
                {
                  const unsigned int m = i % lattice.n_surface;
                  out << i << ',' << positions[i][0] << ',' << positions[i][1] << ',' << positions[i][2]
                      << ',' << lattice.layer[i] << ',' << lattice.reference[i][0] << ','
                      << lattice.reference[i][1] << ',' << lattice.reference[i][2] << ','
                      << curv.gaussian[m] << ',' << curv.mean[m] << ',' << (interior[m] ? 1 : 0) << '\n';
                }
            });
          }
      }

    if (root)
      {
        write_file_atomically(context.output_path("convergence.csv"), [&](std::ostream &out) {
          out << "iteration,time,energy,max force,step,evaluations,seconds\n" << std::setprecision(12);
          for (const auto &r : history)
            out << r.iteration << ',' << relaxer_->time_per_iteration() * r.iteration << ',' << r.energy << ',' << r.max_force << ',' << r.step << ','
                << r.evaluations << ',' << r.seconds << '\n';
        });
        if (convergence_plot)
          {
            write_file_atomically(context.output_path("convergence_plot.py"),
                                  [](std::ostream &out) { out << plot_script; });
            const std::string cmd = "cd '" + context.output_directory().string() +
                                    "' && /usr/bin/python3 convergence_plot.py '" + relaxer_name +
                                    "' > /dev/null 2>&1";
            if (std::system(cmd.c_str()) != 0)
              log << "  (convergence.png not drawn: /usr/bin/python3 with matplotlib is needed; "
                     "convergence.csv has the data)"
                  << std::endl;
          }
      }
    context.set_main_result("mid_surface.vtp");
    if (!result.converged)
      log << "  warning: the relaxation did not converge (" << result.reason << ")" << std::endl;
  }
} // namespace topofem::spring_lattice

TOPOFEM_REGISTER_MODEL(
  "spring lattice",
  "Shape programming of thin or thick sheets: a lattice of springs whose rest lengths follow a "
  "pattern of spontaneous deformation, relaxed to force balance (3D only).",
  [](unsigned int dim) { return std::make_unique<topofem::spring_lattice::SpringLatticeModel>(dim); },
  &topofem::spring_lattice::SpringLatticeModel::declare_parameters)
