#include "ndrl/sweep/local.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <thread>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/run_status.hpp"
#include "ndrl/sweep/detail.hpp"

namespace ndrl::sweep {
namespace fs = std::filesystem;
using namespace detail;

namespace {

// Set by the signal handlers of the launcher and of run-cell.
volatile sig_atomic_t g_stop_signal = 0;
volatile sig_atomic_t g_child_pid = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  if (g_child_pid > 0) ::kill(static_cast<pid_t>(g_child_pid), sig);
}

// Installs on_stop_signal for SIGINT, SIGTERM and SIGHUP (without SA_RESTART, so waits wake up)
// and restores the previous handlers when it goes out of scope.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < 3; ++i) ::sigaction(kSignals[i], &action, &previous_[i]);
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < 3; ++i) ::sigaction(kSignals[i], &previous_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction previous_[3] {};
};

}  // namespace

int run_sweep_cell(const Sweep& sweep, int index, int threads, const std::string& log_level) {
  if (index < 0 || index >= static_cast<int>(sweep.cells.size()))
    throw_bad_value("cell", std::to_string(index),
                    ("must be a cell index in [0, " + std::to_string(sweep.cells.size() - 1) + "]").c_str());
  const SweepCell& cell = sweep.cells[static_cast<std::size_t>(index)];
  const fs::path dir = sweep.cell_dir(cell);
  fs::create_directories(dir);
  // One run per cell at a time, whichever launcher (two local sweeps, a Slurm task next to a
  // local sweep) asks: an exclusive lock on <cell>/run.lock, held until this process and the
  // ndrl run it starts (which inherits the descriptor) have both ended, so it is never left
  // behind by a crash. A cell whose lock is held is skipped with kCellBusyExit.
  const fs::path lock_path = dir / "run.lock";
  const int lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT, 0644);
  if (lock_fd < 0) throw Error(ExitCode::failure, "cannot open '" + lock_path.string() + "': " + std::strerror(errno));
  if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(lock_fd);
    if (err != EWOULDBLOCK)
      throw Error(ExitCode::failure, "cannot lock '" + lock_path.string() + "': " + std::strerror(err));
    std::printf("cell %d (%s) is being run by another process (%s is locked); skipped\n", index, cell.name.c_str(),
                lock_path.c_str());
    return kCellBusyExit;
  }
  const CellStatus previous = read_cell_status(dir);
  if (previous.state == CellState::done) {
    std::printf("cell %d (%s) is already done\n", index, cell.name.c_str());
    return 0;
  }
  CellStatus status;
  status.state = CellState::running;
  status.host = hostname();
  status.pid = ::getpid();
  status.attempt = previous.attempt + 1;
  status.started_unix = now_unix();
  if (const char* job = std::getenv("SLURM_ARRAY_JOB_ID")) {
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    status.slurm_job = std::string(job) + "_" + (task ? task : "?");
  } else if (const char* job_id = std::getenv("SLURM_JOB_ID")) {
    status.slurm_job = job_id;
  }
  write_cell_status(dir, status);

  std::vector<std::string> argv{ndrl_executable().string(), "--threads", std::to_string(threads), "--log-level",
                                log_level, "run", cell.config.string(), "--out", dir.string()};
  for (const auto& a : cell.assignments()) argv.push_back(a);
  std::string command;
  for (const auto& a : argv) command += (command.empty() ? "" : " ") + shell_quote(a);
  const fs::path log = dir / "stdout.log";
  append_line(log, "==== " + local_time_text() + " attempt " + std::to_string(status.attempt) + " on " + status.host +
                       ": " + command);
  std::printf("cell %d (%s): %s\n", index, cell.name.c_str(), command.c_str());
  std::fflush(stdout);

  int wait_status = 0;
  {
    StopSignals stop;
    const pid_t child = spawn_logged(argv, log, false);
    g_child_pid = child;
    while (::waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
    }
    g_child_pid = 0;
    record_end(status, wait_status);
    if (status.exit_code == 0) status.state = CellState::done;
    else status.state = g_stop_signal != 0 ? CellState::interrupted : CellState::failed;
    if (status.state == CellState::interrupted) status.signal = g_stop_signal;
  }
  append_line(log, "==== " + local_time_text() + " " + state_name(status.state) + ": " + end_text(status) + " after " +
                       format_duration(elapsed_s(status)));
  write_cell_status(dir, status);
  std::printf("cell %d (%s) %s: %s\n", index, cell.name.c_str(), state_name(status.state), end_text(status).c_str());
  if (status.state == CellState::done) return 0;
  return status.state == CellState::interrupted ? 128 + status.signal : 1;
}

int run_sweep_local(const Sweep& sweep, const LocalOptions& options) {
  const int cores = available_cores();
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1, cores / sweep.spec.resources.cpus);
  // A cell gets the CPUs its sweep file asks for (as a Slurm task does), never more than its share
  // of the machine: on 2 shared cores a hopper SAC epoch ran 19x slower with 2 threads than with 1.
  const int threads = std::max(1, std::min(sweep.spec.resources.cpus, cores / jobs));
  const std::vector<int> selected = parse_cell_selection(options.cells, static_cast<int>(sweep.cells.size()));
  std::vector<int> todo;
  int done = 0;
  for (int index : selected) {
    const SweepCell& cell = sweep.cells[static_cast<std::size_t>(index)];
    const CellStatus s = read_cell_status(sweep.cell_dir(cell));
    if (s.state == CellState::done) {
      ++done;
    } else if (running_here(s)) {
      std::printf("cell %d (%s) is being run by process %ld; skipped\n", cell.index, cell.name.c_str(), s.pid);
    } else {
      todo.push_back(cell.index);
    }
  }
  const int total = static_cast<int>(selected.size());
  const std::string of_all = total < static_cast<int>(sweep.cells.size())
                                 ? " (--cells " + options.cells + " of " + std::to_string(sweep.cells.size()) + ")"
                                 : "";
  std::printf("sweep %s: %d cells%s (%d done, %zu to run), %d at a time with %d LibTorch threads each; %s\n",
              sweep.spec.name.c_str(), total, of_all.c_str(), done, todo.size(), jobs, threads,
              (sweep.dir / "cells").c_str());
  if (options.dry_run) {
    for (int index : selected) {
      const SweepCell& cell = sweep.cells[static_cast<std::size_t>(index)];
      const CellStatus s = read_cell_status(sweep.cell_dir(cell));
      std::string args;
      for (const auto& a : cell.assignments()) args += " " + a;
      std::printf("  %-40s %-11s ndrl run %s%s\n", cell.name.c_str(), state_name(s.state), cell.config.c_str(),
                  args.c_str());
    }
    std::printf("dry run: nothing started\n");
    return 0;
  }

  const std::string exe = ndrl_executable().string();
  // As given, not made absolute (the cells share this working directory): a sweep launched with
  // a relative --out logs relative paths, and its directory holds no trace of where it was made.
  const std::string sweep_dir = sweep.dir.string();
  std::map<pid_t, int> running;  // supervisor pid -> cell index
  std::vector<int> failed;
  std::size_t next = 0;
  double finished_time = 0;
  int finished_here = 0;
  const auto started = std::chrono::steady_clock::now();
  auto progress = [&](const SweepCell& cell, const std::string& what) {
    const std::size_t left = todo.size() - next + running.size();
    std::string eta;
    if (finished_here > 0 && left > 0)
      eta = ", ETA " + format_duration(finished_time / finished_here * std::ceil(static_cast<double>(left) / jobs));
    progress::before_log_line();  // a live line (a terminal) is cleared first and drawn again after
    std::printf("[%d/%d done, %zu running, %zu failed] cell %d (%s) %s%s\n", done, total, running.size(), failed.size(),
                cell.index, cell.name.c_str(), what.c_str(), eta.c_str());
    std::fflush(stdout);
    progress::after_log_line();
  };
  // The cells this launcher runs to their end, done or failed, with the running ones' fractions
  // from their status.yaml (so the rate and ETA move before a cell ends).
  progress::Phase bar("sweep " + sweep.spec.name, static_cast<double>(todo.size()), "cells");
  // Cells take minutes to hours and each start and end has its own line above: a plain line
  // every 10 min is enough (NDRL_PROGRESS_EVERY still sets another).
  bar.set_plain_every(600.0);
  SweepWork work(static_cast<int>(todo.size()));
  double last_look = -1e300;
  auto update_bar = [&] {
    const double now = progress::now_s();
    if (now - last_look < progress::kStatusEvery) return;
    last_look = now;
    for (const auto& [pid, index] : running) {
      try {
        const RunReport r = read_run_report(sweep.cell_dir(sweep.cells[static_cast<std::size_t>(index)]));
        if (r.state == RunState::running && r.run_total > 0) work.running(index, r.run_done / r.run_total);
      } catch (const std::exception&) {
        // not begun yet (no config.yaml): nothing to add
      }
    }
    bar.retotal(work.total());
    bar.update(work.done());
  };

  StopSignals stop;
  bool stopping = false;
  while (true) {
    while (!g_stop_signal && static_cast<int>(running.size()) < jobs && next < todo.size()) {
      const SweepCell& cell = sweep.cells[static_cast<std::size_t>(todo[next++])];
      const fs::path dir = sweep.cell_dir(cell);
      // Another launcher may have taken or finished this cell since the list was made.
      const CellStatus now = read_cell_status(dir);
      if (now.state == CellState::done) {
        ++done;
        progress(cell, "done by another process; skipped");
        continue;
      }
      if (running_here(now)) {
        progress(cell, "is being run by process " + std::to_string(now.pid) + "; skipped");
        continue;
      }
      fs::create_directories(dir);
      const pid_t pid = spawn_logged({exe, "--threads", std::to_string(threads), "--log-level", options.log_level, "sweep",
                               "run-cell", sweep_dir, std::to_string(cell.index)},
                              dir / "stdout.log", true);
      running[pid] = cell.index;
      progress(cell, "started");
    }
    if (running.empty()) break;
    if (g_stop_signal && !stopping) {
      stopping = true;
      std::printf("signal %d: stopping %zu running cells (a rerun resumes them)\n", static_cast<int>(g_stop_signal),
                  running.size());
      std::fflush(stdout);
      for (const auto& [pid, index] : running) ::kill(-pid, SIGTERM);
    }
    int wait_status = 0;
    const pid_t pid = ::waitpid(-1, &wait_status, WNOHANG);
    if (pid <= 0) {
      update_bar();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepCell& cell = sweep.cells[static_cast<std::size_t>(it->second)];
    running.erase(it);
    const fs::path dir = sweep.cell_dir(cell);
    if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == kCellBusyExit) {
      // Its lock was held: another process runs it and records its end.
      progress(cell, "is being run by another process; skipped");
      continue;
    }
    CellStatus s = read_cell_status(dir);
    if (s.state == CellState::running || s.state == CellState::pending) {
      // The supervisor itself died before it could record the end.
      record_end(s, wait_status);
      s.state = stopping ? CellState::interrupted : CellState::failed;
      write_cell_status(dir, s);
    }
    if (s.state == CellState::done) {
      ++done;
      ++finished_here;
      work.finished(cell.index);
      finished_time += elapsed_s(s);
      progress(cell, "done in " + format_duration(elapsed_s(s)));
    } else if (s.state == CellState::failed) {
      failed.push_back(cell.index);
      ++finished_here;
      work.finished(cell.index);
      finished_time += elapsed_s(s);
      progress(cell, "failed (" + end_text(s) + "), see " + (dir / "stdout.log").string());
    } else {
      progress(cell, std::string(state_name(s.state)));
    }
    sweep.write_index();
  }
  sweep.write_index();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("sweep %s: %d/%d cells done in %s", sweep.spec.name.c_str(), done, total, format_duration(wall).c_str());
  if (!failed.empty()) {
    std::printf("; %zu failed:", failed.size());
    for (int index : failed) std::printf(" %s", sweep.cells[static_cast<std::size_t>(index)].name.c_str());
  }
  std::printf("; index %s\n", (sweep.dir / "sweep.csv").c_str());
  std::fflush(stdout);
  if (g_stop_signal) return 128 + g_stop_signal;
  return failed.empty() ? 0 : 1;
}

}  // namespace ndrl::sweep
