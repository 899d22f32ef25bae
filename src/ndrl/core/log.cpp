#include "ndrl/core/log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "ndrl/core/error.hpp"

namespace ndrl {
namespace {
std::shared_ptr<spdlog::sinks::basic_file_sink_mt> g_file_sink;
}

void init_logging(const std::string& level) {
  auto existing = spdlog::get("ndrl");
  if (!existing) {
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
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

Progress::Progress(std::string label, long long total, std::string unit, double log_every_s)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      log_every_s_(log_every_s),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_ && tty_ && done_ > 0) std::fputc('\n', stderr);
}

std::string Progress::line(long long done) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0 && total_ > done ? static_cast<double>(total_ - done) / rate : 0.0;
  const double pct = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 0.0;
  return fmt::format("{}: {}/{} {} ({:.1f}%), {:.1f} {}/s, elapsed {:.0f}s, ETA {:.0f}s", label_, done,
                     total_, unit_, pct, rate, unit_, elapsed, eta);
}

void Progress::update(long long done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (tty_) {
    if (since < 0.2 && done < total_) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r%s\033[K", line(done).c_str());
    std::fflush(stderr);
  } else if (since >= log_every_s_) {
    last_draw_ = now;
    logger()->info("{}", line(done));
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_) std::fputc('\n', stderr);
  logger()->info("{}", line(done_));
}

}  // namespace ndrl
