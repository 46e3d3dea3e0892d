// PNG plots of a vertex-model run (Omega(t), T1 rate, energy, shape index) by
// Debian's /usr/bin/python3 with matplotlib, if present. The script is written
// into the output directory (plot_statistics.py) so that it can be rerun.

#include <topofem/core/atomic_file.h>
#include <topofem/core/run_context.h>
#include <topofem/vertex_model/plots.h>

#include <cstdlib>
#include <filesystem>

namespace topofem::vertex_model
{
  namespace
  {
    const char *script = R"PY(#!/usr/bin/python3
"""Plots a TopoFEM vertex-model statistics file: python3 plot_statistics.py [directory]"""
import os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

d = sys.argv[1] if len(sys.argv) > 1 else "."
names, rows = [], []
for line in open(os.path.join(d, "statistics")):
    if line.startswith("#"):
        names.append(line.split(":", 1)[1].strip())
    elif line.strip():
        rows.append([float(v) for v in line.split()])
data = np.array(rows)
s = {n: data[:, i] for i, n in enumerate(names)}
x = s["time"] if "time" in s else s["iteration"]
panels = [c for c in ["Omega_z", "|Omega|", "rotational order", "T1 rate", "energy", "mean shape index"] if c in s]
fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3))
for ax, c in zip(np.atleast_1d(axes), panels):
    ax.plot(x, s[c])
    ax.set_xlabel("time" if "time" in s else "iteration")
    ax.set_title(c)
fig.tight_layout()
fig.savefig(os.path.join(d, "statistics.png"), dpi=110)
)PY";
  } // namespace

  void
  write_plots(RunContext &context)
  {
    if (!context.is_root())
      return;
    const std::filesystem::path file = context.output_path("plot_statistics.py");
    write_file_atomically(file, [](std::ostream &out) { out << script; });
    if (!std::filesystem::exists("/usr/bin/python3"))
      {
        context.log() << "Vertex model: no /usr/bin/python3, so no plots (run " << file.string()
                      << " elsewhere)" << std::endl;
        return;
      }
    const std::string command = "/usr/bin/python3 '" + file.string() + "' '" +
                                context.output_directory().string() + "' > /dev/null 2>&1";
    if (std::system(command.c_str()) == 0)
      context.log() << "Vertex model: plots in statistics.png" << std::endl;
    else
      context.log() << "Vertex model: plotting failed (matplotlib missing?); statistics are complete"
                    << std::endl;
  }
} // namespace topofem::vertex_model
