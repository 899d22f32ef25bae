#include "ndrl/core/run_dir.hpp"

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl {
namespace fs = std::filesystem;

RunDir RunDir::open(const fs::path& path, const std::string& resolved_config_yaml) {
  RunDir dir;
  dir.path_ = path;
  const fs::path config = path / "config.yaml";
  if (fs::exists(config)) {
    const std::string existing = read_file(config);
    if (existing != resolved_config_yaml)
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
