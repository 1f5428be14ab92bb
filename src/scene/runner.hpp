#pragma once
// The run loop: a validated scene -> only the components it names -> outputs.
#include <csignal>
#include <filesystem>
#include <string>

#include "core/output.hpp"
#include "scene/schema.hpp"

namespace sedrans::scene {

struct RunOptions {
  std::filesystem::path out_dir;
  bool quiet = false;
  // Continue the transport run checkpointed in out_dir (out_dir/checkpoint.bin,
  // written for this scene); scene.resolved.toml is then left as it is.
  bool resume = false;
  // Set (to the signal number) by a SIGINT/SIGTERM handler: the run stops
  // after the current step, writes a checkpoint and the outputs so far.
  const volatile std::sig_atomic_t* interrupt = nullptr;
  // Testing: stop (checkpoint + outputs, as on a signal) once this much
  // simulated time of the run is done; < 0: off.
  double stop_after = -1.0;
  // Testing: make one grain's velocity NaN once this much simulated time is
  // done (a provoked blow-up); < 0: off.
  double inject_blowup_at = -1.0;
};

// Runs the scene and writes into out_dir: scene.resolved.toml, the profile
// tables (gnuplot-ready text) and summary.json (scalars + run time). Every
// file is written atomically; on an error nothing half-written is left.
// A transport run also writes out_dir/checkpoint.bin every
// transport.checkpoint_interval and when stopped early; summary.json then
// has "complete" = false (true at the end of the run).
core::Summary run_scene(const Scene& scene, const RunOptions& options);

// The checks run_scene does before it runs anything (conversion of the scene
// into its components, the cross-key checks of each kind): throws
// InputError; `sedrans check` calls it.
void check_scene(const Scene& scene);

}  // namespace sedrans::scene
