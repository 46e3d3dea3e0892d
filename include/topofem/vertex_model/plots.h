#pragma once
// PNG plots of the statistics of a vertex-model run (statistics.png), drawn by
// /usr/bin/python3 + matplotlib when available; never fatal.

namespace topofem
{
  class RunContext;
}

namespace topofem::vertex_model
{
  void
  write_plots(RunContext &context);
} // namespace topofem::vertex_model
