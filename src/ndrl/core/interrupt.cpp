#include "ndrl/core/interrupt.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <string>
#include <vector>

namespace ndrl {

namespace {

// The handler may only touch lock-free atomics and call write(2) and _exit(2), so the message
// is formatted beforehand, whenever the activity changes, into one of two buffers: the handler
// prints the one g_ready names while the other is rewritten.
constexpr std::size_t kMessageCapacity = 1024;
char g_message[2][kMessageCapacity];
std::atomic<std::size_t> g_message_size[2];
std::atomic<int> g_ready{0};
std::atomic<int> g_writes{0};   // atomic writes in progress
std::atomic<int> g_pending{0};  // the signal that came during one, else 0
std::atomic<bool> g_exiting{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<std::size_t>::is_always_lock_free &&
              std::atomic<bool>::is_always_lock_free);

std::vector<std::string> g_activities;

void publish() {
  std::string where;
  for (const auto& a : g_activities) where += (where.empty() ? "" : ", ") + a;
  const std::string tail = "; rerun the same command to continue\n";
  std::string text = where.empty() ? "ndrl: interrupted" : "ndrl: interrupted at " + where;
  text.resize(std::min(text.size(), kMessageCapacity - tail.size()));
  text += tail;
  const int next = 1 - g_ready.load();
  std::memcpy(g_message[next], text.data(), text.size());
  g_message_size[next].store(text.size());
  g_ready.store(next);
}

[[noreturn]] void exit_interrupted(int sig) {
  if (!g_exiting.exchange(true)) {
    const int i = g_ready.load();
    (void)!::write(STDERR_FILENO, g_message[i], g_message_size[i].load());
    ::_exit(128 + sig);
  }
  for (;;) ::pause();  // another thread is printing and exiting
}

extern "C" void on_interrupt(int sig) {
  // The order matters against ~AtomicWriteGuard on another thread: either the handler sees no
  // write in progress, or the write's end sees the pending signal (or both, and one exits).
  g_pending.store(sig);
  if (g_writes.load() == 0) exit_interrupted(sig);
}

}  // namespace

void install_interrupt_handlers() {
  publish();
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;  // the handler returns only to let a write finish: nothing sees EINTR
  for (const int sig : {SIGINT, SIGTERM}) {
    struct sigaction previous {};
    ::sigaction(sig, nullptr, &previous);
    if (previous.sa_handler != SIG_IGN) ::sigaction(sig, &action, nullptr);
  }
}

Activity::Activity(const std::string& what) {
  g_activities.push_back(what);
  publish();
}

Activity::~Activity() {
  g_activities.pop_back();
  publish();
}

AtomicWriteGuard::AtomicWriteGuard() { g_writes.fetch_add(1); }

AtomicWriteGuard::~AtomicWriteGuard() {
  if (g_writes.fetch_sub(1) == 1)
    if (const int sig = g_pending.load()) exit_interrupted(sig);
}

namespace {
std::atomic<void (*)()> g_interruption_hook{nullptr};
}  // namespace

InterruptionHook::InterruptionHook(void (*hook)()) : previous_(g_interruption_hook.exchange(hook)) {}
InterruptionHook::~InterruptionHook() { g_interruption_hook.store(previous_); }

void interruption_point() {
  if (auto* hook = g_interruption_hook.load(std::memory_order_relaxed)) hook();
}

}  // namespace ndrl
