#pragma once
// The run loop: a validated scene -> only the components it names -> outputs.
#include <filesystem>
#include <string>

#include "core/output.hpp"
#include "scene/schema.hpp"

namespace sedrans::scene {

struct RunOptions {
  std::filesystem::path out_dir;
  bool quiet = false;
};

// Runs the scene and writes into out_dir: scene.resolved.toml, the profile
// tables (gnuplot-ready text) and summary.json (scalars + run time). Every
// file is written atomically; on an error nothing half-written is left.
core::Summary run_scene(const Scene& scene, const RunOptions& options);

}  // namespace sedrans::scene
