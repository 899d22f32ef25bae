// A run directory: the resolved config, logs, metrics and checkpoints of one run.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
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

// The CPU as a /proc/cpuinfo text names its first processor: "model name (family F model M)", no comma in it,
// since one model name covers CPUs of different speeds (this project's grid ran on an "AMD EPYC"
// of family 25 model 17 and one of family 26 model 2); "unknown" when the text names none.
// provenance.csv's cpu column, read from /proc/cpuinfo.
std::string cpu_description(const std::string& cpuinfo_text);
// provenance.csv's header. `resumed`: "yes" when the start found checkpoints of an earlier one
// and goes on from them, "no" when it began from nothing (the numbers of earlier starts, if any,
// are then replaced), so the rows from the last "no" on are the starts whose work the run holds.
// A file with the header of builds before the cpu or resumed column gets this one and an empty
// cell for each missing column in its earlier rows when a run appends to it.
inline constexpr const char* kProvenanceHeader = "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid,cpu,resumed";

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
  // `goes_on_from`, when given, says whether the run's checkpoints/ directory holds what this
  // run restores (provenance.csv's resumed column): an experiment that restores only a complete
  // set of files (the MuJoCo loop's manifest.yaml) passes its own test, since a kill between
  // writes can leave files it does not go on from. Without it, any file there counts.
  using GoesOnFrom = std::function<bool(const std::filesystem::path& checkpoints)>;
  //
  // The directory is this process's while any copy of the RunDir lives: an open-file-description
  // lock on active.lock (released by the kernel when the process ends, however it ends), so a second
  // process opening it is refused with BadInput, and `ndrl status` tells a running run from a
  // stopped one. Its status.yaml (core/progress.hpp) says "running" from here on, and
  // "finished" when the last copy goes out of scope normally ("stopped" if an exception unwinds).
  static RunDir open(const std::filesystem::path& path, const std::string& resolved_config_yaml,
                     const Reresolve& reresolve = {}, const GoesOnFrom& goes_on_from = {});

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  std::filesystem::path checkpoints() const { return path_ / "checkpoints"; }
  bool resumed() const { return resumed_; }

  struct Session;  // the lock and status of the open directory (run_dir.cpp)

 private:
  std::filesystem::path path_;
  bool resumed_ = false;
  std::shared_ptr<Session> session_;
};

// The lock file of a run directory (RunDir::open).
inline constexpr const char* kRunLockFile = "active.lock";
// Whether a RunDir holds `dir`'s lock (another process's, or another open of this process's).
// It only asks the kernel, so it never disturbs the run.
bool run_dir_locked(const std::filesystem::path& dir);

}  // namespace ndrl
