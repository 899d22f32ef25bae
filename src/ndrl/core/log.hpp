// Logging: one spdlog logger, "ndrl", to stderr and optionally to a run's log.txt.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

namespace ndrl {

// Sets up the "ndrl" logger on stderr at `level` (trace, debug, info, warn, error, off).
void init_logging(const std::string& level = "info");
// Adds (or replaces) the file sink that appends to `path`.
void log_to_file(const std::filesystem::path& path);
std::shared_ptr<spdlog::logger> logger();

// Shows the advance of a long job: on a terminal a redrawn line with rate and ETA, otherwise
// a plain log line every `log_every_s` seconds.
class Progress {
 public:
  Progress(std::string label, long long total, std::string unit = "steps", double log_every_s = 10.0);
  ~Progress();
  void update(long long done);
  void finish();

 private:
  std::string line(long long done) const;

  std::string label_;
  long long total_;
  std::string unit_;
  double log_every_s_;
  bool tty_;
  bool finished_ = false;
  long long done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace ndrl
