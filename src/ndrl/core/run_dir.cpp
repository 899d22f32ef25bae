#include "ndrl/core/run_dir.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <exception>

#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl {
namespace fs = std::filesystem;

namespace {

Provenance& process_provenance() {
  static Provenance provenance;
  return provenance;
}

void append_provenance(const fs::path& file) {
  const Provenance& p = process_provenance();
  std::string text = fs::exists(file) ? read_file(file) : "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid\n";
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  text += csv_row(when, p.commit, p.gemm, p.cpu_kernels, p.threads, host, ::getpid());
  write_file_atomic(file, text);
}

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
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw BadInput("run directory '" + path.string() + "' exists and is not a directory");
  require_writable_dir("--out", path);
  if (fs::exists(config)) {
    const std::string existing = read_file(config);
    if (!same_run(existing, resolved_config_yaml, reresolve))
      throw BadInput("run directory '" + path.string() + "' holds another config (" +
                     first_line_difference(existing, resolved_config_yaml) +
                     "); use another --out or remove it");
    dir.resumed_ = true;
  } else {
    write_file_atomic(config, resolved_config_yaml);
  }
  fs::create_directories(dir.checkpoints());
  append_provenance(dir.file("provenance.csv"));
  return dir;
}

void set_provenance(Provenance provenance) { process_provenance() = std::move(provenance); }

}  // namespace ndrl
