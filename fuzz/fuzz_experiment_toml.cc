// LoadExperiment on arbitrary TOML, written to a file in a per-process temporary folder.
// Comment lines "#scale NAME" choose a scale and "#! key=value" add command-line overrides,
// so the fuzzer reaches those paths too. (A `file = ...` key may read other files.)
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/run/experiment_config.h"

namespace {

const std::filesystem::path& TempDir() {
  static const std::filesystem::path dir = [] {
    std::string templ = (std::filesystem::temp_directory_path() / "ltt-fuzz-toml-XXXXXX").string();
    if (!mkdtemp(templ.data())) std::abort();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(TempDir(), ec);
    });
    return std::filesystem::path(templ);
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = (TempDir() / "experiment.toml").string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) std::abort();
  }
  std::string scale;
  std::vector<std::string> overrides;
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind("#scale ", 0) == 0) scale = l.substr(7);
    if (l.rfind("#! ", 0) == 0) overrides.push_back(l.substr(3));
  }
  try {
    const ltt::ExperimentConfig c = ltt::LoadExperiment(path, scale, overrides);
    if (c.hash != ltt::HexDigest(c.resolved_text)) std::abort();
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  return 0;
}
