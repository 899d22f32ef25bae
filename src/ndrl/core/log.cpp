#include "ndrl/core/log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <algorithm>

#include "ndrl/core/error.hpp"
#include "ndrl/core/progress.hpp"

namespace ndrl {
namespace {
std::shared_ptr<spdlog::sinks::basic_file_sink_mt> g_file_sink;

// stderr, in colour on a terminal; a live progress line is cleared before each log line and
// drawn again after it.
class ConsoleSink : public spdlog::sinks::stderr_color_sink_mt {
 public:
  void log(const spdlog::details::log_msg& msg) override {
    progress::before_log_line();
    spdlog::sinks::stderr_color_sink_mt::log(msg);
    progress::after_log_line();
  }
};
}

void init_logging(const std::string& level) {
  auto existing = spdlog::get("ndrl");
  if (!existing) {
    auto console = std::make_shared<ConsoleSink>();
    console->set_pattern("[%H:%M:%S] %^%l%$ %v");
    existing = std::make_shared<spdlog::logger>("ndrl", console);
    spdlog::register_logger(existing);
  }
  const auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off")
    throw BadInput("field 'log_level' = " + level + ": must be one of trace, debug, info, warn, error, off");
  existing->set_level(parsed);
  // Every info line reaches log.txt at once, so `tail -f` follows a long run (a few lines a second at most).
  existing->flush_on(spdlog::level::info);
}

std::shared_ptr<spdlog::logger> logger() {
  auto l = spdlog::get("ndrl");
  if (!l) {
    init_logging();
    l = spdlog::get("ndrl");
  }
  return l;
}

void log_to_file(const std::filesystem::path& path) {
  auto l = logger();
  auto& sinks = l->sinks();
  if (g_file_sink) sinks.erase(std::remove(sinks.begin(), sinks.end(), g_file_sink), sinks.end());
  g_file_sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path.string(), false);
  g_file_sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] %l %v");
  sinks.push_back(g_file_sink);
}

void log_to_file_only(const std::string& message) {
  if (!g_file_sink) return;
  auto l = logger();
  if (!l->should_log(spdlog::level::info)) return;
  g_file_sink->log(spdlog::details::log_msg(l->name(), spdlog::level::info, message));
  g_file_sink->flush();
}

}  // namespace ndrl
