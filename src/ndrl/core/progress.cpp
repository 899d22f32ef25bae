#include "ndrl/core/progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <vector>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/log.hpp"

namespace ndrl::progress {
namespace fs = std::filesystem;

Estimate estimate(double advanced, double remaining, double elapsed_s) {
  Estimate e;
  if (elapsed_s <= 0.0 || advanced <= 0.0) return e;
  e.rate = advanced / elapsed_s;
  e.eta_s = std::max(0.0, remaining) / e.rate;
  return e;
}

UnitTrend unit_trend(const std::vector<UnitPoint>& points) {
  UnitTrend t;
  double w = 0.0, wx = 0.0, wy = 0.0;
  for (const auto& p : points) {
    w += p.weight;
    wx += p.weight * p.index;
    wy += p.weight * p.seconds;
  }
  if (points.empty() || w <= 0.0) return t;
  const double mx = wx / w, my = wy / w;
  double sxx = 0.0, sxy = 0.0;
  for (const auto& p : points) {
    sxx += p.weight * (p.index - mx) * (p.index - mx);
    sxy += p.weight * (p.index - mx) * (p.seconds - my);
  }
  if (sxx <= 0.0) {
    t.intercept = my;
    return t;
  }
  t.slope = sxy / sxx;
  t.intercept = my - t.slope * mx;
  const auto n = points.size();
  if (n < 3) return t;
  double rss = 0.0;
  for (const auto& p : points) {
    const double r = p.seconds - (t.intercept + t.slope * p.index);
    rss += p.weight * r * r;
  }
  // A point of m units is their mean, with 1/m of one unit's variance: weight m, and the
  // per-unit residual variance rss / (n - 2).
  t.slope_se = std::sqrt(rss / static_cast<double>(n - 2) / sxx);
  t.growing = n >= 4 && t.slope > 0.0 && t.slope > 2.0 * t.slope_se;
  return t;
}

double trend_seconds_left(const UnitTrend& trend, int current, double fraction, int total) {
  auto cost = [&](int unit) { return std::max(0.0, trend.intercept + trend.slope * unit); };
  if (current >= total) return 0.0;
  double left = (1.0 - std::clamp(fraction, 0.0, 1.0)) * cost(current);
  for (int u = current + 1; u < total; ++u) left += cost(u);
  return left;
}

std::string growth_text(const std::string& unit, double seconds_per_unit) {
  // format_duration prints "?" for what is not a finite duration (NaN fails the comparison).
  const std::string by = seconds_per_unit < 10.0 ? fmt::format("{:.1f}s", seconds_per_unit) : format_duration(seconds_per_unit);
  return fmt::format("({}s growing by {} each)", unit, by);
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m {:02}s", s / 60, s % 60);
  if (s < 86400) return fmt::format("{}h {:02}m", s / 3600, (s % 3600) / 60);
  return fmt::format("{}d {:02}h", s / 86400, (s % 86400) / 3600);
}

std::string format_rate(double per_second) {
  if (!std::isfinite(per_second) || per_second < 0) return "?";
  if (per_second >= 100) return fmt::format("{:.0f}", per_second);
  if (per_second >= 10) return fmt::format("{:.1f}", per_second);
  if (per_second >= 1) return fmt::format("{:.2f}", per_second);
  return fmt::format("{:#.3g}", per_second);
}

namespace {

std::string format_count(double x) {
  if (std::fabs(x - std::round(x)) < 1e-9) return fmt::format("{}", static_cast<long long>(std::llround(x)));
  return fmt::format("{:.1f}", x);
}

// One run of the process (nested runs stack; the innermost is reported).
struct RunTrack {
  fs::path dir;
  std::string experiment, config, seed, started_utc;
  std::string unit;
  int total = 0, done_at_start = 0, done = 0;
  bool planned = false;
  double plan_s = 0.0;
  // The units done when this process first finished one (-1: none yet), and when: once a later
  // one has finished, the rate leaves out the time up to it (a run's start-up, its warm-up and
  // its first, larger model round; a resume's restore).
  int first_done = -1;
  double first_done_s = 0.0;
  bool unit_finished_here() const { return first_done >= 0; }
  // The units finished here after the first one, for the trend (unit_trend), and when the last
  // of them finished.
  std::vector<UnitPoint> later_units;
  double last_done_s = 0.0;
  std::vector<std::pair<std::string, double>> fields;
  double last_write_s = -1e300;
};

struct State {
  std::recursive_mutex mutex;
  std::function<double()> clock;
  std::optional<Mode> forced;
  bool quiet = false;
  std::string config_name;
  std::vector<RunTrack> runs;
  std::vector<Phase*> phases;  // innermost last
  std::string live;            // the live line on screen; "" when none
  double last_draw_s = -1e300;
  std::optional<double> last_plain_s;  // none until the first phase
};

State& state() {
  static State s;
  return s;
}

std::string utc_now() {
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return when;
}

int terminal_width() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 10) return w.ws_col;
  return 120;
}

void draw_live(State& s, const std::string& line) {
  std::string shown = line;
  const auto width = static_cast<std::size_t>(terminal_width() - 1);
  if (shown.size() > width) shown = shown.substr(0, width);  // one screen row, or \r cannot rewrite it
  std::fprintf(stderr, "\r%s\033[K", shown.c_str());
  std::fflush(stderr);
  s.live = shown;
}

void clear_live(State& s) {
  if (s.live.empty()) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  s.live.clear();
}

// A plain line: to the console and log.txt (plain mode), or to log.txt alone.
void plain_line(const std::string& line) {
  if (mode() == Mode::plain)
    logger()->info("{}", line);
  else
    log_to_file_only(line);
}

struct RunEta {
  double done_now = 0.0;  // units, with the sharing phase's fraction of the current one
  Estimate e;
  bool estimate = true;
  std::optional<double> growth_s;  // seconds more per unit, where the ETA follows the trend
};

std::optional<RunEta> run_eta(const State& s, double now) {
  if (s.runs.empty() || !s.runs.back().planned || s.runs.back().total <= 0) return std::nullopt;
  const RunTrack& r = s.runs.back();
  double fraction = 0.0;
  const Phase* sharing = nullptr;
  for (auto it = s.phases.rbegin(); it != s.phases.rend(); ++it)
    if ((*it)->share() == Share::run) {
      sharing = *it;
      fraction = std::min(sharing->fraction(), 0.999);
      break;
    }
  RunEta eta;
  eta.done_now = std::min<double>(r.total, r.done + fraction);
  if (r.unit_finished_here() && r.done > r.first_done) {
    eta.e = estimate(eta.done_now - r.first_done, r.total - eta.done_now, now - r.first_done_s);
  } else if (r.unit_finished_here()) {
    eta.e = estimate(eta.done_now - r.done_at_start, r.total - eta.done_now, now - r.plan_s);
  } else if (const auto rest = sharing ? sharing->estimate_now().eta_s : std::nullopt) {
    // No unit finished yet: this one takes what has passed since the plan (a model round
    // before the sharing phase, a restore) and the rest of the sharing phase at its own rate,
    // and each later unit as long. The run's overall fraction would stretch that first part
    // over the whole run: a 10-minute model round and 2% of the first epoch's steps read as days.
    const double unit_s = (now - r.plan_s) + *rest;
    if (unit_s > 0.0) {
      eta.e.rate = 1.0 / unit_s;
      eta.e.eta_s = *rest + unit_s * (r.total - r.done - 1);
    }
  }
  const UnitTrend trend = unit_trend(r.later_units);
  if (trend.growing && eta.e.eta_s) {
    eta.e.eta_s = trend_seconds_left(trend, r.done, fraction, r.total);
    eta.growth_s = trend.slope;
  }
  if (eta.done_now >= r.total) eta.e.eta_s = 0.0;
  eta.estimate = !r.unit_finished_here();
  return eta;
}

// `brief`: the live line's form, which must fit a terminal row ("(estimate)" for the full note).
std::string run_eta_text(const State& s, double now, bool brief = false) {
  const auto eta = run_eta(s, now);
  if (!eta) return "";
  const RunTrack& r = s.runs.back();
  std::string text = fmt::format("run: {} {}/{}, ETA {}", r.unit, std::min(r.done + 1, r.total), r.total,
                                 eta->e.eta_s ? format_duration(*eta->e.eta_s) : "?");
  if (eta->estimate) text += brief ? " (estimate)" : " (estimate until one " + r.unit + " has finished)";
  if (eta->growth_s && !brief)
    text += " " + growth_text(r.unit, *eta->growth_s);
  return text;
}

void write_status(State& s, double now, const std::string& state_name) {
  if (s.runs.empty()) return;
  RunTrack& r = s.runs.back();
  r.last_write_s = now;
  YAML::Emitter out;
  out << YAML::BeginMap;
  auto put = [&](const std::string& key, const auto& value) { out << YAML::Key << key << YAML::Value << value; };
  put("experiment", r.experiment);
  put("config", r.config);
  put("seed", r.seed);
  put("state", state_name);
  put("pid", static_cast<long long>(::getpid()));
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  put("host", std::string(host));
  put("started_utc", r.started_utc);
  put("updated_utc", utc_now());
  put("updated_unix", static_cast<long long>(std::time(nullptr)));
  if (const auto eta = run_eta(s, now)) {
    put("run_unit", r.unit);
    put("run_total", r.total);
    put("run_done", eta->done_now);
    put("run_rate_per_s", eta->e.rate);
    if (eta->e.eta_s) put("run_eta_s", *eta->e.eta_s);
    put("run_eta_estimate", eta->estimate);
    if (eta->growth_s) put("run_unit_growth_s", *eta->growth_s);
  }
  if (!s.phases.empty()) {
    const Phase& p = *s.phases.back();
    const auto e = p.estimate_now();
    put("phase", p.label());
    put("phase_done", p.done());
    put("phase_total", p.total());
    put("phase_unit", p.unit());
    put("phase_line", p.line());
    put("phase_rate_per_s", e.rate);
    if (e.eta_s && p.total() > 0) put("phase_eta_s", *e.eta_s);
  }
  for (const auto& [key, value] : r.fields) put(key, value);
  out << YAML::EndMap;
  try {
    write_file_atomic(r.dir / "status.yaml",
                      "# What this run's process last said of itself; `ndrl status DIR` reads it.\n" +
                          std::string(out.c_str()) + "\n");
  } catch (const std::exception& e) {
    logger()->warn("could not write {}: {}", (r.dir / "status.yaml").string(), e.what());
  }
}

void maybe_write_status(State& s, double now, double every) {
  if (!s.runs.empty() && now - s.runs.back().last_write_s >= every) write_status(s, now, "running");
}

}  // namespace

void set_clock(std::function<double()> clock) {
  std::lock_guard lock(state().mutex);
  state().clock = std::move(clock);
}

double now_s() {
  auto& s = state();
  if (s.clock) return s.clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {
double g_plain_every = kPlainEvery;
bool g_plain_every_from_env = false;
}

void configure_from_env() {
  const char* value = std::getenv("NDRL_PROGRESS_EVERY");
  if (value == nullptr) return;
  char* end = nullptr;
  const double s = std::strtod(value, &end);
  if (end == value || *end != '\0' || !std::isfinite(s) || s <= 0)
    throw BadInput(std::string("environment variable NDRL_PROGRESS_EVERY = ") + value +
                   ": must be a number of seconds > 0 (between plain progress lines; default 30)");
  g_plain_every = s;
  g_plain_every_from_env = true;
}

double plain_every() { return g_plain_every; }
bool plain_every_from_env() { return g_plain_every_from_env; }

void set_quiet(bool quiet) { state().quiet = quiet; }
void force_mode(std::optional<Mode> mode) { state().forced = mode; }

Mode mode() {
  const auto& s = state();
  if (s.forced) return *s.forced;
  if (s.quiet) return Mode::quiet;
  static const bool tty = ::isatty(STDERR_FILENO) == 1;
  return tty ? Mode::live : Mode::plain;
}

void set_config_name(const std::string& config_path) {
  std::lock_guard lock(state().mutex);
  state().config_name = config_path;
}

void begin_run(const fs::path& dir, const std::string& config_yaml) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  RunTrack r;
  r.dir = dir;
  try {
    const YAML::Node yaml = YAML::Load(config_yaml);
    if (yaml.IsMap() && yaml["experiment"]) r.experiment = yaml["experiment"].as<std::string>();
    if (yaml.IsMap() && yaml["seed"]) r.seed = yaml["seed"].as<std::string>();
  } catch (const std::exception&) {
  }
  r.config = s.config_name;
  s.config_name.clear();  // one run's name; the next run of the process (Python) names its own
  r.started_utc = utc_now();
  s.runs.push_back(std::move(r));
  write_status(s, now_s(), "running");
}

void end_run(const fs::path& dir, bool finished) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (s.runs.empty() || s.runs.back().dir != dir) return;
  clear_live(s);
  write_status(s, now_s(), finished ? "finished" : "stopped");
  s.runs.pop_back();
}

void plan_run(const std::string& unit, int total, int done) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (s.runs.empty()) return;
  RunTrack& r = s.runs.back();
  r.unit = unit;
  r.total = total;
  r.done = r.done_at_start = std::min(done, total);
  r.planned = true;
  r.first_done = -1;
  r.later_units.clear();
  r.plan_s = now_s();
  write_status(s, r.plan_s, "running");
}

void unit_done(int done) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (s.runs.empty() || !s.runs.back().planned) return;
  RunTrack& r = s.runs.back();
  const int before = r.done;
  const double now = now_s();
  r.done = std::min(done, r.total);
  if (r.done > r.done_at_start && !r.unit_finished_here()) {
    r.first_done = r.done;
    r.first_done_s = r.last_done_s = now;
  } else if (r.unit_finished_here() && r.done > before) {
    // units before .. done-1 (0-based) finished since the last one: one point at their mean index
    const int m = r.done - before;
    r.later_units.push_back({before + (m - 1) / 2.0, (now - r.last_done_s) / m, static_cast<double>(m)});
    r.last_done_s = now;
  }
  write_status(s, now, "running");
}

void set_field(const std::string& key, double value) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (s.runs.empty()) return;
  auto& fields = s.runs.back().fields;
  const auto it = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == key; });
  if (it == fields.end())
    fields.emplace_back(key, value);
  else
    it->second = value;
}

Stages::Stages(const std::vector<bool>& done) {
  done_ = static_cast<int>(std::count(done.begin(), done.end(), true));
  plan_run("stage", static_cast<int>(done.size()), done_);
}

std::string run_eta_text() {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  return run_eta_text(s, now_s());
}

Phase::Phase(std::string label, double total, std::string unit, Share share, double start)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      share_(share),
      start_done_(start),
      start_s_(now_s()),
      done_(start),
      plain_every_(plain_every()) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (!s.last_plain_s) s.last_plain_s = start_s_;
  s.phases.push_back(this);
  maybe_write_status(s, start_s_, 1.0);
}

Phase::~Phase() {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  const double now = now_s();
  const bool was_drawn = !s.live.empty() && !s.phases.empty() && s.phases.back() == this;
  s.phases.erase(std::remove(s.phases.begin(), s.phases.end(), this), s.phases.end());
  if (was_drawn) clear_live(s);
  const double elapsed = now - start_s_;
  if (elapsed >= plain_every()) {
    const auto e = estimate(done_ - start_done_, 0.0, elapsed);
    plain_line(fmt::format("{}: {}/{} {} in {} ({} {}/s)", label_, format_count(done_), format_count(total_), unit_,
                           format_duration(elapsed), format_rate(e.rate), unit_));
  }
  maybe_write_status(s, now, 1.0);
}

void Phase::set_plain_every(double seconds) {
  if (!plain_every_from_env()) plain_every_ = seconds;
}

double Phase::fraction() const { return total_ > 0 ? std::clamp(done_ / total_, 0.0, 1.0) : 0.0; }

Estimate Phase::estimate_now() const { return estimate(done_ - start_done_, total_ - done_, now_s() - start_s_); }

std::string Phase::line(bool brief) const {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  const double now = now_s();
  const auto e = estimate(done_ - start_done_, total_ - done_, now - start_s_);
  const bool open_ended = total_ <= 0;  // e.g. an ensemble fit until its holdout stops improving
  std::string text = open_ended ? fmt::format("{}: {} {} (until it stops improving), ", label_, format_count(done_), unit_)
                                : fmt::format("{}: {}/{} {} ({:.0f}%), ", label_, format_count(done_),
                                              format_count(total_), unit_, 100.0 * fraction());
  text += e.eta_s ? fmt::format("{} {}/s", format_rate(e.rate), unit_) : "rate ?";
  text += fmt::format(", elapsed {}", format_duration(now - start_s_));
  if (!open_ended) text += ", ETA " + (e.eta_s ? format_duration(*e.eta_s) : std::string("?"));
  const std::string run = run_eta_text(s, now, brief);
  if (!run.empty()) text += "; " + run;
  return text;
}

void Phase::update(double done) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  done_ = done;
  const double now = now_s();
  const bool innermost = !s.phases.empty() && s.phases.back() == this;
  if (innermost && mode() == Mode::live && (now - s.last_draw_s >= kRedrawEvery || done_ >= total_)) {
    s.last_draw_s = now;
    draw_live(s, line(/*brief=*/true));
  }
  if (innermost && s.last_plain_s && now - *s.last_plain_s >= plain_every_) {
    s.last_plain_s = now;
    plain_line(line());
  }
  maybe_write_status(s, now, std::min(kStatusEvery, plain_every()));
}

void before_log_line() {
  auto& s = state();
  s.mutex.lock();
  if (!s.live.empty()) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
}

void after_log_line() {
  auto& s = state();
  if (!s.live.empty()) {
    std::fprintf(stderr, "%s\033[K", s.live.c_str());
    std::fflush(stderr);
  }
  s.mutex.unlock();
}

}  // namespace ndrl::progress
