// Progress of long phases (fits, GAN rounds, SAC loops, epochs, evaluations, sweeps) and of the
// whole run: on a terminal one live line rewritten in place, elsewhere a plain log line at most
// every 30 s, and the run's status.yaml, which `ndrl status RUN_DIR` reads from any shell.
//
// A phase is an object that lives while the phase runs:
//   progress::Phase steps("epoch 3/20 env steps", 5000, "steps", progress::Share::run);
//   for (...) steps.update(done);
// A run (one RunDir) says how long it is in units (epochs, stages) with plan_run() and
// unit_done(); its ETA is measured in this process, and is an estimate until one unit has
// finished here (before that it extrapolates from the phase that shares its unit). Where the
// units after the first grow longer beyond noise, it follows their trend (unit_trend).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ndrl::progress {

// ---- Arithmetic (independent of clocks and output, unit-tested) ----

struct Estimate {
  double rate = 0.0;            // units per second over `elapsed_s`
  std::optional<double> eta_s;  // seconds to go at that rate; none while nothing advanced
};
// `advanced` units in `elapsed_s` seconds, `remaining` to go.
Estimate estimate(double advanced, double remaining, double elapsed_s);
// Units whose cost grows as the run goes on (an MBPO epoch refits its ensemble on a pool that
// grows with every epoch): each finished unit's index (0-based) and seconds, and how many units
// the point stands for (a jump of several units at once is one point at their mean index, each
// unit taking its share of the time). A weighted least-squares line through them, seconds =
// intercept + slope * index; `growing` when at least 4 points carry a slope above 2 standard
// errors, and only then does the run's ETA follow the line instead of the mean rate.
struct UnitPoint {
  double index = 0.0, seconds = 0.0, weight = 1.0;
};
struct UnitTrend {
  double intercept = 0.0, slope = 0.0, slope_se = 0.0;
  bool growing = false;
};
UnitTrend unit_trend(const std::vector<UnitPoint>& points);
// Seconds left on the line: the rest of unit `current` (0-based; `fraction` of it done) and every
// unit after it up to `total`, each at least 0 s.
double trend_seconds_left(const UnitTrend& trend, int current, double fraction, int total);
// 42s, 3m 05s, 2h 14m, 3d 02h.
std::string format_duration(double seconds);
// How much longer each unit of a growing run takes, as the console line and `ndrl status` both
// print it: "(epochs growing by 0.3s each)", one decimal below 10 s, else format_duration.
std::string growth_text(const std::string& unit, double seconds_per_unit);
// 0.0123/s as "0.0123", 14.2, 1,234: three significant figures at least, no exponent.
std::string format_rate(double per_second);

// ---- Clock and console ----

// Seconds on a monotonic clock. Tests install a fake one; {} restores the real one.
void set_clock(std::function<double()> clock);
double now_s();

// live: a line redrawn in place on stderr (a terminal); plain: a log line at most every
// kPlainEvery seconds (a log file, a Slurm task, CI); quiet: nothing on the console.
// log.txt gets the plain lines in every mode.
enum class Mode { live, plain, quiet };
inline constexpr double kPlainEvery = 30.0;  // the default; NDRL_PROGRESS_EVERY=S sets another
inline constexpr double kRedrawEvery = 0.2;
inline constexpr double kStatusEvery = 10.0;
// `--quiet`: quiet whatever stderr is. Otherwise live when stderr is a terminal, else plain.
void set_quiet(bool quiet);
// Reads NDRL_PROGRESS_EVERY (seconds between plain lines, > 0): BadInput naming it when it is
// not a number > 0. main() calls it first.
void configure_from_env();
double plain_every();
// Whether NDRL_PROGRESS_EVERY chose plain_every() (a phase then keeps it: set_plain_every is ignored).
bool plain_every_from_env();
// Tests: force a mode (none: back to the rule above).
void force_mode(std::optional<Mode> mode);
Mode mode();

// ---- The run ----

// What `ndrl run` was given, for status.yaml (set before the run opens its directory).
void set_config_name(const std::string& config_path);
// RunDir::open: status.yaml in `dir` from now on, "running". `config_yaml` is the resolved
// config (its experiment and seed keys are recorded).
void begin_run(const std::filesystem::path& dir, const std::string& config_yaml);
// The run's directory is closed: status.yaml says finished, or stopped when `finished` is false
// (an error unwound the run).
void end_run(const std::filesystem::path& dir, bool finished);
// The run is `total` units long ("epoch", "stage"), `done` of them finished before this process.
void plan_run(const std::string& unit, int total, int done);
// `done` units are finished in all.
void unit_done(int done);
// A counter of the run for status.yaml and `ndrl status` (env_steps, last_eval_return, ...).
void set_field(const std::string& key, double value);

// A run made of stages (fits, SAC policies, cells): plans it with one unit a stage, those done
// before this process counted, and counts off each stage this process finishes.
class Stages {
 public:
  explicit Stages(const std::vector<bool>& done);
  void finished() { unit_done(++done_); }

 private:
  int done_ = 0;
};

// The run's ETA as the live line says it: "" without a plan.
std::string run_eta_text();

// ---- A phase ----

enum class Share { none, run };  // run: this phase's fraction is the fraction of the run's current unit

class Phase {
 public:
  // `start` units were done before this process began the phase (a resumed fit): the rate
  // counts from there.
  Phase(std::string label, double total, std::string unit, Share share = Share::none, double start = 0.0);
  ~Phase();
  Phase(const Phase&) = delete;
  Phase& operator=(const Phase&) = delete;

  // `done` of `total` units so far.
  void update(double done);
  void advance(double by = 1.0) { update(done_ + by); }
  // A total learnt on the way (a sweep learns how far its resumed cells had got).
  void retotal(double total) { total_ = total; }
  // Plain lines of this phase (while it is the innermost) at most every `seconds` instead of
  // plain_every(), unless NDRL_PROGRESS_EVERY set the interval. A sweep's cells take hours.
  void set_plain_every(double seconds);
  double plain_interval() const { return plain_every_; }
  // The text of the line: "label: done/total unit (pct%), rate unit/s, elapsed, ETA; run ETA";
  // `brief` (the live line) says "(estimate)" where the plain line explains it.
  std::string line(bool brief = false) const;
  const std::string& label() const { return label_; }
  const std::string& unit() const { return unit_; }
  double done() const { return done_; }
  double total() const { return total_; }
  Share share() const { return share_; }
  double fraction() const;
  Estimate estimate_now() const;

 private:
  std::string label_, unit_;
  double total_;
  Share share_;
  double start_done_, start_s_;
  double done_;
  double plain_every_;
};

// The console sink calls these around every log line, so a live line is cleared first and
// drawn again after it.
void before_log_line();
void after_log_line();

}  // namespace ndrl::progress
