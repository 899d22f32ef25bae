#include "ndrl/core/run_dir.hpp"

#include <exception>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl {
namespace fs = std::filesystem;

namespace {

// Whether `existing`, read by this build, is the same run as `resolved`; an existing config
// this build cannot read (a key since removed, say) is not.
bool same_run(const std::string& existing, const std::string& resolved, const RunDir::Reresolve& reresolve) {
  if (existing == resolved) return true;
  if (!reresolve) return false;
  try {
    return reresolve(existing) == resolved;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

RunDir RunDir::open(const fs::path& path, const std::string& resolved_config_yaml, const Reresolve& reresolve) {
  remove_stale_temporaries(path);  // a run killed in a write left them; nothing of this one is being written
  RunDir dir;
  dir.path_ = path;
  const fs::path config = path / "config.yaml";
  if (fs::exists(config)) {
    const std::string existing = read_file(config);
    if (!same_run(existing, resolved_config_yaml, reresolve))
      throw BadInput("run directory '" + path.string() + "' holds another config (" +
                     first_line_difference(existing, resolved_config_yaml) +
                     "); use another --out or remove it");
    dir.resumed_ = true;
  } else if (fs::exists(path) && !fs::is_directory(path)) {
    throw BadInput("run directory '" + path.string() + "' exists and is not a directory");
  } else {
    fs::create_directories(path);
    write_file_atomic(config, resolved_config_yaml);
  }
  fs::create_directories(dir.checkpoints());
  return dir;
}

}  // namespace ndrl
