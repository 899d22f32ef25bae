// SIGINT and SIGTERM: one line on stderr and exit 130 / 143, never in the middle of an atomic
// write. Ending there would leave the write's temporary and lose the write; ending between two
// writes is what every run's resume already handles, as a kill can come anywhere.
#pragma once

#include <string>

#include "ndrl/core/error.hpp"

namespace ndrl {

// Installs the handlers for SIGINT and SIGTERM (main() only). A signal ignored when the process
// started (a background job of a non-interactive shell) stays ignored. The handler exits
// at once when no atomic write is in progress, otherwise when the write has renamed its file,
// printing "ndrl: interrupted at <activity>; rerun the same command to continue".
void install_interrupt_handlers();

// What the process is doing, for the interrupt message, while this object lives: nested ones
// add to the outer, e.g. "runs/x" then "runs/x, fitting models.pt". Main thread only.
class Activity {
 public:
  explicit Activity(const std::string& what);
  ~Activity();
  Activity(const Activity&) = delete;
  Activity& operator=(const Activity&) = delete;
};

// Brackets each atomic write (write_file_atomic): a SIGINT or SIGTERM that arrives inside it
// takes effect when the outermost bracket ends.
class AtomicWriteGuard {
 public:
  AtomicWriteGuard();
  ~AtomicWriteGuard();
  AtomicWriteGuard(const AtomicWriteGuard&) = delete;
  AtomicWriteGuard& operator=(const AtomicWriteGuard&) = delete;
};

// For embedders (the Python module), whose process keeps its own signal handlers: while an
// InterruptionHook lives, every safe point of the core (interruption_point(), called where a
// run logs a metric: each epoch, episode or fit step) calls `hook`, which throws Interrupted
// to end the call. A run ended so resumes as after a kill. Hooks nest; the innermost is called.
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& message) : Error(ExitCode::failure, message) {}
};
class InterruptionHook {
 public:
  explicit InterruptionHook(void (*hook)());
  ~InterruptionHook();
  InterruptionHook(const InterruptionHook&) = delete;
  InterruptionHook& operator=(const InterruptionHook&) = delete;

 private:
  void (*previous_)();
};
void interruption_point();

}  // namespace ndrl
