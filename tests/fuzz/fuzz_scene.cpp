// Fuzz target for the scene parser: any byte string must either load or be
// refused with an InputError; any other exception, a crash, a leak or UB
// (under the sanitizers) is a bug. Built two ways:
//  - with clang -fsanitize=fuzzer (make fuzz): libFuzzer explores from the corpus;
//  - with any compiler and FUZZ_REPLAY_MAIN: replays the corpus as a ctest.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "scene/schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scene = sedrans::scene::load_scene_text(text, "fuzz.toml");
    (void)scene.to_toml();
  } catch (const sedrans::InputError&) {
    // refused with a message: the expected outcome for most inputs
  }
  return 0;
}

#ifdef FUZZ_REPLAY_MAIN
#include <filesystem>
#include <iostream>

#include "core/output.hpp"
int main(int argc, char** argv) {
  int n = 0;
  for (int i = 1; i < argc; ++i)
    for (const auto& e : std::filesystem::directory_iterator(argv[i])) {
      const std::string s = sedrans::core::read_file(e.path());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
      ++n;
    }
  std::cout << "replayed " << n << " corpus inputs without a crash or an unexpected exception\n";
  return n > 0 ? 0 : 1;
}
#endif
