// Replays inputs through a fuzz target's LLVMFuzzerTestOneInput without libFuzzer, so that ordinary
// (GCC, ASan) builds run the committed crash regressions and the seed corpora as tests.
// Usage: fuzz_replay_NAME FILE_OR_DIR...   (exit 0 when every input passes; a failing input aborts)
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "slosh/common/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::size_t n = 0;
  for (int i = 1; i < argc; ++i) {
    std::vector<fs::path> files;
    if (!fs::exists(argv[i])) {
      std::fprintf(stderr, "replay: %s does not exist (no inputs there yet)\n", argv[i]);
      continue;
    }
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::recursive_directory_iterator(argv[i]))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
    for (const auto& f : files) {
      const std::string bytes = slosh::read_text_file(f);
      std::fprintf(stderr, "replay %s (%zu bytes)\n", f.string().c_str(), bytes.size());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++n;
    }
  }
  std::printf("replayed %zu inputs\n", n);
  return n > 0 ? 0 : 1;
}
