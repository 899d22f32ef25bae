// A run directory: the resolved config, logs, metrics and checkpoints of one run.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace ndrl {

// What produced a run, set once by main(): RunDir::open appends a row of it to the run's
// provenance.csv at every start, so a resumed run says which build did each part.
struct Provenance {
  std::string commit = "unknown";  // git describe of the source tree at configure time
  std::string gemm = "unknown";    // the GEMM backend (core/gemm.hpp)
  std::string cpu_kernels = "unknown";  // LibTorch's CPU capability (AVX2, AVX512)
  int threads = 0;                 // LibTorch intra-op threads
};
void set_provenance(Provenance provenance);

class RunDir {
 public:
  // Creates `path` (and checkpoints/) and writes config.yaml, or reopens a directory that
  // holds the very same resolved config (a resume). A directory holding another config is
  // refused with BadInput, naming the first differing line, so two runs never mix.
  // `reresolve`, when given, resolves a config.yaml text as this build would (defaults for the
  // keys it lacks): a directory written by an older build, whose config.yaml lacks options added
  // since, resumes when its text re-resolves to `resolved_config_yaml`, i.e. when the new options
  // hold their defaults. Its config.yaml is left as it is.
  using Reresolve = std::function<std::string(const std::string& existing_yaml)>;
  static RunDir open(const std::filesystem::path& path, const std::string& resolved_config_yaml,
                     const Reresolve& reresolve = {});

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  std::filesystem::path checkpoints() const { return path_ / "checkpoints"; }
  bool resumed() const { return resumed_; }

 private:
  std::filesystem::path path_;
  bool resumed_ = false;
};

}  // namespace ndrl
