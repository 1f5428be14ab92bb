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
  // A folder that already holds a run (core::run_files) is refused unless
  // force (its sedrans files are removed first) or resume.
  bool force = false;
  // Where the run is, for a signal handler (RunPhase; null: not told).
  volatile std::sig_atomic_t* phase = nullptr;
  // Testing: raise this signal twice while the first checkpoint is being
  // written (after its bytes are made, before they are renamed into place),
  // as `timeout` does with its two SIGTERMs; 0: off.
  int raise_in_checkpoint = 0;
};

// What the run is doing, as RunOptions::phase tells a signal handler:
// elsewhere (preparing the bed, the first fluid solve, a kind without
// checkpoints) a stop can only end the process; in the transport step loop
// a signal is heeded at the end of the current step (checkpoint + outputs);
// while a checkpoint is written a signal must wait for the write to end. A
// transport run that returns leaves run_phase_checkpoint (its outputs are
// written, a signal waits for the caller's exit); one that throws, other.
enum RunPhase : int { run_phase_other = 0, run_phase_loop = 1, run_phase_checkpoint = 2 };

// Takes the folder's lock (core::FolderLock; a folder in use by another run
// is refused), removes the temporaries a killed run left, refuses a folder
// that holds a run (unless force: emptied of sedrans files first, or
// resume), then runs the scene and writes into out_dir: scene.resolved.toml, the profile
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
