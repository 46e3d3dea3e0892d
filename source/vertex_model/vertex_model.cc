// The run of the vertex model: time integration or passive relaxation, with a
// statistics row and a frame per output interval.

#include <topofem/core/atomic_file.h>
#include <topofem/core/checkpoint.h>
#include <topofem/core/progress.h>
#include <topofem/core/run_context.h>
#include <topofem/core/time_series.h>
#include <topofem/vertex_model/analysis.h>
#include <topofem/vertex_model/integrators.h>
#include <topofem/vertex_model/plots.h>
#include <topofem/vertex_model/vertex_model.h>
#include <topofem/vertex_model/vtp_output.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace topofem::vertex_model
{
  namespace
  {
    std::string
    frame_name(const unsigned int k)
    {
      std::ostringstream s;
      s << "frames/tissue_" << std::setw(5) << std::setfill('0') << k << ".vtp";
      return s.str();
    }

    double
    wall_seconds(const std::chrono::steady_clock::time_point start)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    // The frame index of a checkpoint (output.txt): count, then "time file" per frame.
    void
    save_frames(std::ostream &out, const TimeSeriesIndex &index)
    {
      out << std::setprecision(17) << index.frames().size() << '\n';
      for (const auto &[time, file] : index.frames())
        out << time << ' ' << file << '\n';
    }

    std::vector<std::pair<double, std::string>>
    read_frames(const std::filesystem::path &file)
    {
      std::ifstream in(file);
      std::size_t   n = 0;
      in >> n;
      std::vector<std::pair<double, std::string>> frames(in ? n : 0);
      for (auto &[time, name] : frames)
        in >> time >> name;
      if (!in)
        throw std::runtime_error("the frame index of the checkpoint is unreadable: " + file.string());
      return frames;
    }
  } // namespace

  void
  VertexModel::run(RunContext &context)
  {
    context.log() << "Vertex model: " << tissue.n_cells() << " cells, " << tissue.n_vertices()
                  << " junctions, " << tissue.n_bonds() << " bonds";
    if (params.active.sphere_constraint)
      context.log() << ", on the sphere R = " << params.active.sphere_radius;
    context.log() << std::endl;
    for (const std::string &w : input_warnings)
      context.log() << "Warning: " << w << std::endl;
    if (params.mode == RunMode::relaxation)
      run_relaxation(context);
    else
      run_dynamics(context);
    if (params.plots)
      write_plots(context);
  }

  void
  VertexModel::run_dynamics(RunContext &context)
  {
    if (params.initial_relaxation && !restart)
      {
        const RelaxationResult r = relax_tissue(tissue, params.mechanics, params.relaxation,
                                                params.t1_enabled ? &params.t1 : nullptr);
        context.log() << "Vertex model: initial passive relaxation, " << r.iterations << " iterations, "
                      << r.t1_transitions << " T1 and " << r.t2_transitions << " T2 transitions, W " << r.initial_energy << " -> " << r.energy
                      << ", max |grad W| = " << r.gradient_norm << std::endl;
      }
    const auto wall_start = std::chrono::steady_clock::now();
    Dynamics   dynamics(params.mechanics, params.active);
    dynamics.set_network(tissue.network());
    State s;
    s.x = tissue.positions();
    s.p = restart ? tissue.polarities() : initial_polarity(s.x);
    if (!restart)
      dynamics.project(s);

    std::unique_ptr<Integrator> integrator;
    const double                l0       = std::sqrt(params.mechanics.preferred_area);
    const bool                  adaptive = params.integrator != IntegratorKind::explicit_euler;
    if (params.integrator == IntegratorKind::dormand_prince)
      integrator = std::make_unique<DormandPrince>(params.tolerance, l0, params.dt_min, params.dt_max);
    else if (params.integrator == IntegratorKind::rosenbrock)
      integrator = std::make_unique<Rosenbrock>(params.tolerance, l0, params.dt_min, params.dt_max,
                                                params.rotating_frame);
    else
      integrator = std::make_unique<ExplicitEuler>();

    std::mt19937_64 rng(params.seed + 0x9e3779b97f4a7c15ULL);
    TimeSeriesIndex pvd(context.output_path("tissue.pvd"));
    if (params.write_frames)
      context.set_main_result("tissue.pvd");
    Progress progress(context.log(), 0, params.end_time);

    double        t = 0, dt = params.time_step;
    unsigned long step = 0;
    unsigned int  t1_total = 0;
    // The loop's bookkeeping, all of it in periodic checkpoints. Its integration
    // seconds: wall time of the steps, noise and T1s (no analysis, no output);
    // wall_seconds: of the runs before a resumed one; with Source = checkpoint,
    // the T2 count starts anew.
    LoopState     loop;
    State         rate;
    // Rosenbrock after a resume: the factorisation count once its factorisation is rebuilt (max: none)
    constexpr unsigned long none = std::numeric_limits<unsigned long>::max();
    unsigned long           rebuilt_factorisation = none;
    const double  eps = 1e-9 * std::max(1.0, params.end_time);
    if (restart)
      {
        const CheckpointState &c = restart->state;
        t        = c.time;
        step     = c.step;
        t1_total = c.t1_total;
        if (adaptive && c.dt > 0)
          dt = c.dt;
        std::istringstream state(c.rng_state);
        state >> rng;
        loop.next_frame = t;
        if (resume_from) // a periodic checkpoint: the loop continues where it stopped
          {
            loop = *c.loop;
            dynamics.restore(loop.force_evaluations, loop.cell_velocity);
            if (auto *ros = dynamic_cast<Rosenbrock *>(integrator.get()))
              {
                ros->restore_factorisation(dynamics, loop.factorised_positions, loop.factorised_step,
                                           loop.factorisations);
                if (!loop.factorised_positions.empty())
                  {
                    context.log() << "Vertex model: Rosenbrock's factorisation in use at the checkpoint rebuilt (step "
                                  << loop.factorised_step << ")" << std::endl;
                    rebuilt_factorisation = loop.factorisations;
                  }
              }
            loop.factorised_positions = {};
            std::ifstream statistics(*resume_from / "statistics.txt");
            context.statistics().restore(statistics);
            if (context.is_root())
              pvd.restore(read_frames(*resume_from / "output.txt"));
            context.log() << "Vertex model: resumed from the checkpoint " << resume_from->string() << " at t = " << t
                          << ", step " << step << std::endl;
          }
        else
          context.log() << "Vertex model: restart from the checkpoint at t = " << t << ", step " << step
                        << std::endl;
      }

    // A checkpoint of the state between two steps (after the noise and the T1s).
    const MPI_Comm communicator         = context.communicator();
    unsigned long  last_checkpoint      = restart ? step : std::numeric_limits<unsigned long>::max();
    double         last_checkpoint_wall = 0;
    auto           checkpoint_state     = [&](const bool with_loop) {
      tissue.set_positions(s.x);
      tissue.set_polarities(s.p);
      CheckpointState c{t, dt, step, t1_total, {}, std::nullopt};
      std::ostringstream generator;
      generator << rng;
      c.rng_state = generator.str();
      if (with_loop)
        {
          c.loop                    = loop;
          c.loop->wall_seconds      = loop.wall_seconds + wall_seconds(wall_start);
          c.loop->force_evaluations = dynamics.n_evaluations();
          c.loop->cell_velocity     = dynamics.cell_velocities();
          c.loop->factorised_positions.clear();
          if (const auto *ros = dynamic_cast<const Rosenbrock *>(integrator.get()))
            {
              if (!ros->factorisation(dynamics.network(), c.loop->factorised_positions, c.loop->factorised_step))
                c.loop->factorised_positions.clear();
              c.loop->factorisations = ros->n_factorisations();
            }
        }
      return c;
    };
    auto write_periodic_checkpoint = [&]() {
      const auto directory = checkpoint::write(context.output_directory(), step, communicator, [&](const auto &directory) {
        if (!context.is_root())
          return;
        write_checkpoint(directory / "state.txt", tissue, checkpoint_state(true));
        write_file_atomically(directory / "statistics.txt", [&](std::ostream &out) { context.statistics().save(out); });
        write_file_atomically(directory / "output.txt", [&](std::ostream &out) { save_frames(out, pvd); });
        write_fingerprint(directory / "parameters.txt", params.fingerprint);
      });
      last_checkpoint      = step;
      last_checkpoint_wall = wall_seconds(wall_start);
      context.log() << "  checkpoint at t = " << t << ", step " << step << ": " << directory.string() << std::endl;
    };

    // A statistics row (and frame) of state `y` at time `time`.
    auto record = [&](const State &y, const double time) {
      dynamics.evaluate(y, rate);
      loop.max_torque_residual = std::max(loop.max_torque_residual, dynamics.torque_residual());
      const CellGeometry &g = dynamics.geometry();
      if (!dynamics.cells_upright(y.x))
        throw std::runtime_error("a cell is folded at t = " + std::to_string(time) +
                                 ": the time step is too large for explicit Euler; reduce it or use "
                                 "the adaptive integrator (Dormand-Prince rejects such steps)");
      tissue.set_positions(y.x); // the analysis walks the mesh
      const FrameAnalysis a = analyse_frame(tissue, dynamics, y, rate.x, g);
      double mean_area = 0, area_dev = 0;
      for (const double A : g.area)
        {
          mean_area += A;
          area_dev += (A - params.mechanics.preferred_area) * (A - params.mechanics.preferred_area);
        }
      mean_area /= g.area.size();
      area_dev = std::sqrt(area_dev / g.area.size());
      Statistics &st = context.statistics();
      st.add("time", time);
      st.add("step", static_cast<double>(step));
      st.add("time step", loop.last_dt);
      st.add("energy", dynamics.energy());
      st.add("Omega_x", a.omega.x);
      st.add("Omega_y", a.omega.y);
      st.add("Omega_z", a.omega.z);
      st.add("|Omega|", norm(a.omega));
      st.add("rotational order", a.rotational_order);
      st.add("polarity order", a.polarity_order);
      st.add("defects", a.n_defects);
      st.add("total winding", a.total_winding);
      st.add("mean shape index", a.shape_index_mean);
      st.add("shape index std", a.shape_index_std);
      st.add("mean area", mean_area);
      st.add("rms area deviation", area_dev);
      st.add("T1 total", t1_total);
      st.add("T1 rate", time > loop.last_frame_time ? loop.t1_since_frame / (time - loop.last_frame_time) : 0.);
      st.add("T2 total", loop.t2_total);
      st.add("max torque residual", loop.max_torque_residual);
      st.add("rejected steps", loop.rejected);
      st.add("force evaluations", static_cast<double>(dynamics.n_evaluations()));
      if (const auto *ros = dynamic_cast<const Rosenbrock *>(integrator.get()))
        st.add("factorisations", static_cast<double>(ros->n_factorisations()));
      st.add("wall seconds", loop.wall_seconds + wall_seconds(wall_start));
      st.add("integration seconds", loop.integration_seconds);
      st.add("integration CPU seconds", loop.integration_cpu_seconds);
      st.end_row();
      loop.t1_since_frame      = 0;
      loop.max_torque_residual = 0;
      loop.last_frame_time     = time;
      if (params.write_frames)
        {
          // Point data: force f - dW/dX (before the constraint) and velocity.
          std::vector<Vec3> f(s.x.size());
          for (std::size_t m = 0; m < f.size(); ++m)
            f[m] = dynamics.traction()[m] + dynamics.passive_force()[m];
          update_properties(tissue, y, g, f, rate.x);
          const std::string name = frame_name(loop.frame);
          write_vtp(context.output_path(name), tissue, time);
          pvd.add_frame(time, name);
        }
      ++loop.frame;
    };

    const bool interpolate_frames = adaptive && params.interpolate_frames;
    State      dense; // a frame inside a step
    while (true)
      {
        if (t >= loop.next_frame - eps)
          {
            record(s, t);
            loop.next_frame = params.frame_interval > 0 ? loop.next_frame + params.frame_interval : t;
            while (loop.next_frame <= t + eps && params.frame_interval > 0)
              loop.next_frame += params.frame_interval;
          }
        if (t >= params.end_time - eps)
          break;
        // Land on frame times and the end time exactly, without disturbing the
        // step-size controller's proposal.
        double dt_try = std::min(dt, params.end_time - t);
        if (params.frame_interval > 0 && !interpolate_frames)
          dt_try = std::min(dt_try, loop.next_frame - t);
        const auto       step_start = std::chrono::steady_clock::now();
        const std::clock_t cpu_start = std::clock();
        const StepResult r          = integrator->step(dynamics, s, dt_try);
        if (rebuilt_factorisation != none)
          {
            if (static_cast<const Rosenbrock &>(*integrator).n_factorisations() == rebuilt_factorisation)
              context.log() << "Vertex model: the first step after the resume continued with the rebuilt factorisation"
                            << std::endl;
            rebuilt_factorisation = none;
          }
        loop.max_torque_residual = std::max(loop.max_torque_residual, dynamics.torque_residual());
        t += r.dt_taken;
        loop.last_dt = r.dt_taken;
        loop.rejected += r.rejected;
        // Frames strictly inside the step: dense output (not timed as integration).
        if (interpolate_frames)
          {
            const double step_seconds = wall_seconds(step_start);
            const double step_cpu     = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
            while (params.frame_interval > 0 && loop.next_frame < t - eps)
              {
                integrator->interpolate(dynamics, 1 - (t - loop.next_frame) / r.dt_taken, dense);
                record(dense, loop.next_frame);
                loop.next_frame += params.frame_interval;
              }
            loop.integration_seconds -= wall_seconds(step_start) - step_seconds;
            loop.integration_cpu_seconds -= double(std::clock() - cpu_start) / CLOCKS_PER_SEC - step_cpu;
          }
        if (adaptive && r.dt_taken >= dt_try * (1 - 1e-12))
          dt = r.dt_next;
        // The adaptive step collapses to its minimum when a cell collapses
        // (a bond whose T1 is refused, a triangle that T2 cannot remove).
        loop.steps_at_minimum = (adaptive && r.dt_taken <= params.dt_min * (1 + 1e-9)) ? loop.steps_at_minimum + 1 : 0;
        if (loop.steps_at_minimum >= 100)
          {
            const CellGeometry &g = dynamics.geometry();
            unsigned int smallest = 0;
            for (unsigned int a = 1; a < g.area.size(); ++a)
              if (g.area[a] < g.area[smallest])
                smallest = a;
            double shortest = 1e300;
            for (const auto &b : dynamics.network().bonds)
              shortest = std::min(shortest, norm(s.x[b.v1] - s.x[b.v0]));
            throw std::runtime_error(
              "the adaptive time step stayed at its minimum for 100 steps at t = " + std::to_string(t) +
              " (shortest bond " + std::to_string(shortest) + ", smallest cell " + std::to_string(smallest) +
              " with " + std::to_string(dynamics.network().n_sides(smallest)) + " sides and area " +
              std::to_string(g.area[smallest]) +
              "): most likely a bond shrinks to zero but cannot be exchanged (its T1 is refused: a "
              "three-sided cell, cells already neighbours, or the exchange would fold a cell), or a "
              "cell collapses that a T2 cannot remove (a triangle next to a triangle, or T2 disabled)");
          }
        ++step;
        if (params.noise_off_time < 0 || t < params.noise_off_time)
          dynamics.apply_noise(s, r.dt_taken, rng);

        const bool t1 = params.t1_enabled && needs_t1(dynamics.network(), s.x, params.t1);
        const bool t2 = params.t2_enabled && needs_t2(dynamics.network(), s.x, params.t2);
        if (t1 || t2)
          {
            tissue.set_positions(s.x);
            tissue.set_polarities(s.p);
            const double       radius = params.active.sphere_constraint ? params.active.sphere_radius : 0.;
            const unsigned int n      = t1 ? perform_t1_transitions(tissue, params.t1, radius) : 0;
            const unsigned int n2     = t2 ? perform_t2_transitions(tissue, params.t2, radius) : 0;
            loop.t2_total += n2;
            if (n + n2 > 0)
              {
                t1_total += n;
                loop.t1_since_frame += n;
                s.x = tissue.positions();
                s.p = tissue.polarities();
                dynamics.set_network(tissue.network());
                dynamics.project(s);
              }
            else
              {
                // A refused T1 is undone geometrically, but its two exchanges may
                // renumber the bond's junctions and halfedges: follow the tissue's
                // numbering (positions unchanged), or the next set_positions(s.x)
                // would swap the two junctions, and a checkpoint of the tissue
                // would not be the state the dynamics continues with.
                const std::vector<Vec3> velocities = dynamics.cell_velocities();
                s.x = tissue.positions();
                s.p = tissue.polarities();
                dynamics.set_network(tissue.network());
                dynamics.restore(dynamics.n_evaluations(), velocities);
              }
          }
        for (const Vec3 &x : s.x)
          if (!std::isfinite(x.x + x.y + x.z))
            throw std::runtime_error("the vertex model diverged at t = " + std::to_string(t) +
                                     " (non-finite positions); reduce the time step");
        loop.integration_seconds += wall_seconds(step_start);
        loop.integration_cpu_seconds += double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        progress.report(step, t, r.dt_taken);
        if (params.checkpoint.due(step, wall_seconds(wall_start) - last_checkpoint_wall, communicator))
          write_periodic_checkpoint();
      }
    if (params.checkpoint.enabled() && last_checkpoint != step)
      write_periodic_checkpoint();
    tissue.set_positions(s.x);
    tissue.set_polarities(s.p);
    if (params.write_checkpoint && context.is_root())
      write_checkpoint(context.output_path("checkpoint.txt"), tissue, checkpoint_state(false));
    context.statistics().write_csv(context.output_directory() / "statistics.csv");
    const double wall = wall_seconds(wall_start);
    context.log() << "Vertex model: " << step << " steps (" << loop.rejected << " rejected), "
                  << dynamics.n_evaluations() << " force evaluations, " << t1_total
                  << " T1 and " << loop.t2_total << " T2 transitions, " << std::setprecision(3) << 1e3 * wall / std::max(1ul, step)
                  << " ms per step (output included)";
    if (const auto *ros = dynamic_cast<const Rosenbrock *>(integrator.get()))
      context.log() << ", " << ros->n_factorisations() << " factorisations";
    context.log() << std::endl;
  }

  void
  VertexModel::run_relaxation(RunContext &context)
  {
    const auto        wall_start = std::chrono::steady_clock::now();
    Network           net        = tissue.network();
    std::vector<Vec3> x          = tissue.positions();
    Dynamics          dynamics(params.mechanics, params.active);
    dynamics.set_network(net);
    State s{x, initial_polarity(x)};
    tissue.set_polarities(s.p);
    TimeSeriesIndex pvd(context.output_path("tissue.pvd"));
    unsigned int    frame = 0;

    auto row = [&](unsigned int iteration, double W, double gradient) {
      CellGeometry g;
      compute_geometry(net, x, g, params.mechanics.cell_area);
      double q = 0;
      for (unsigned int a = 0; a < net.n_cells; ++a)
        q += g.perimeter[a] / std::sqrt(g.area[a]);
      Statistics &st = context.statistics();
      st.add("iteration", iteration);
      st.add("energy", W);
      st.add("max gradient", gradient);
      st.add("mean shape index", q / net.n_cells);
      st.add("wall seconds", wall_seconds(wall_start));
      st.end_row();
    };
    auto write_frame = [&](double label) {
      if (!params.write_frames)
        return;
      s.x = x;
      State rate;
      dynamics.evaluate(s, rate);
      update_properties(tissue, s, dynamics.geometry(), dynamics.passive_force(), rate.x);
      const std::string name = frame_name(frame++);
      write_vtp(context.output_path(name), tissue, label);
      pvd.add_frame(label, name);
      context.set_main_result("tissue.pvd");
    };

    {
      std::vector<Vec3> g;
      const double      W = work_function(net, x, params.mechanics, &g);
      double            gmax = 0;
      for (std::size_t m = 0; m < g.size(); ++m)
        gmax = std::max(gmax, norm(params.active.sphere_constraint ? tangential(g[m], normalized(x[m])) : g[m]));
      row(0, W, gmax);
    }
    write_frame(0);
    const unsigned int     every = 100;
    const RelaxationResult r     = relax_tissue(tissue, params.mechanics, params.relaxation,
                                            params.t1_enabled ? &params.t1 : nullptr,
                                            [&](unsigned int it, double W, double gmax) {
                                              if (it % every == 0)
                                                row(it, W, gmax);
                                            });
    const unsigned int     t1_total = r.t1_transitions;
    x                               = tissue.positions();
    net                             = tissue.network();
    dynamics.set_network(net);
    s.p = tissue.polarities();
    if (r.iterations % every != 0 || r.iterations == 0)
      row(r.iterations, r.energy, r.gradient_norm);
    context.log() << "Vertex model: " << t1_total << " T1 and " << r.t2_transitions
                  << " T2 transitions during the relaxation" << std::endl;
    write_frame(r.iterations);
    tissue.set_positions(x);
    context.log() << "Vertex model: relaxation " << (r.converged ? "converged" : "stopped") << " after "
                  << r.iterations << " iterations, W " << r.initial_energy << " -> " << r.energy
                  << ", max |grad W| = " << r.gradient_norm << std::endl;
  }
} // namespace topofem::vertex_model

TOPOFEM_REGISTER_MODEL("vertex model",
                       "The active vertex model on a sphere (physics.md §2): polygonal cells "
                       "with polarity, alignment, rotational noise and traction, overdamped "
                       "junctions, T1 transitions; TopoSPAM's organoid model made exact. "
                       "Dimension = 3 only.",
                       [](unsigned int) -> std::unique_ptr<topofem::Model> {
                         return std::make_unique<topofem::vertex_model::VertexModel>();
                       },
                       &topofem::vertex_model::VertexModel::declare_parameters)
