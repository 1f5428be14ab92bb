// Fuzz target for the checkpoint reader: any byte string must either restore
// a transport run of tests/fuzz/checkpoint_scene.toml or be refused with an
// InputError; any other exception, a crash, a leak or UB (under the
// sanitizers) is a bug. Each input is read twice: with the checksum checked
// (what `--resume` does) and without it, so that mutated payloads reach the
// section decoders (System::load, CoupledSolver::load, ...) instead of
// stopping at the CRC. Built like fuzz_scene.cpp: libFuzzer (make fuzz) or
// FUZZ_REPLAY_MAIN (corpus replay as a ctest).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "scene/schema.hpp"
#include "scene/transport_checkpoint.hpp"

namespace {
struct Target {
  sedrans::scene::TransportCase c;
  std::uint64_t hash;
};
const Target& target() {
  static const Target t = [] {
    const auto s = sedrans::scene::load_scene(FUZZ_CHECKPOINT_SCENE);
    return Target{sedrans::scene::transport_case(s), sedrans::scene::scene_hash(s)};
  }();
  return t;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Target& t = target();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (bool verify : {true, false}) {
    try {
      sedrans::core::CheckpointReader r(bytes, "fuzz.bin", {t.hash, true, true, verify});
      const auto run = sedrans::scene::restore_transport(t.c, r);
      (void)run.sys->kinetic_energy();
      (void)run.sys->contact_count();  // walks the restored neighbour list
    } catch (const sedrans::InputError&) {
      // refused with a message: the expected outcome for most inputs
    }
  }
  return 0;
}

#ifdef FUZZ_REPLAY_MAIN
#include <filesystem>
#include <iostream>

#include "core/output.hpp"
int main(int argc, char** argv) {
  int n = 0, restored = 0;
  for (int i = 1; i < argc; ++i)
    for (const auto& e : std::filesystem::directory_iterator(argv[i])) {
      const std::string s = sedrans::core::read_file(e.path());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
      try {  // the valid checkpoints of the corpus must restore
        sedrans::core::CheckpointReader r(s, e.path().string(), {target().hash, true, true, true});
        (void)sedrans::scene::restore_transport(target().c, r);
        ++restored;
      } catch (const sedrans::InputError&) {
      }
      ++n;
    }
  std::cout << "replayed " << n << " corpus inputs without a crash or an unexpected exception; " << restored
            << " restored a run\n";
  return n > 0 && restored >= 3 ? 0 : 1;
}
#endif
