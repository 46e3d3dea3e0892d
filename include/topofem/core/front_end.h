#pragma once
// The command line of `topofem`: reads and checks a scene, prepares the output
// directory and runs the chosen model. Kept in the library so tests can call it.
namespace topofem
{
  // Returns the process exit code: 0 success, 1 bad input, 2 failure while running.
  int
  run_front_end(int argc, char **argv);
} // namespace topofem
