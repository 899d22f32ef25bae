// Logging: one spdlog logger, "ndrl", to stderr and optionally to a run's log.txt.
#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <string>

namespace ndrl {

// Sets up the "ndrl" logger on stderr at `level` (trace, debug, info, warn, error, off).
void init_logging(const std::string& level = "info");
// Adds (or replaces) the file sink that appends to `path`.
void log_to_file(const std::filesystem::path& path);
std::shared_ptr<spdlog::logger> logger();

// Writes `message` as an info line to the run's log.txt alone (not the console); nothing
// without a file sink. The progress lines of a terminal or --quiet go there (core/progress.hpp).
void log_to_file_only(const std::string& message);

}  // namespace ndrl
