// interrupt.hpp - what SIGINT and SIGTERM do to a running subcommand.
//
// The handler (async-signal-safe: unlink, write and the atomics below only)
// removes every output temporary still open (output.hpp), prints one line
// saying what was kept (a subcommand sets it with set_interrupt_note; vlmfig
// run names the points journalled and the --resume command), then lets the
// signal take its default action, so the exit status stays 130 / 143 for the
// shell. The computation is not waited for: a long point stops at once.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstring>
#include <string>

namespace vlmfig::cli {

namespace detail {

constexpr int kTempSlots = 4;
constexpr std::size_t kPathMax = 4096;

struct InterruptState {
  char temps[kTempSlots][kPathMax] = {};
  std::atomic<bool> used[kTempSlots] = {};
  // The note: head, then the counter's value (when set), then tail.
  char head[kPathMax] = {};
  char tail[2 * kPathMax] = {};
  std::atomic<const std::atomic<std::size_t>*> counter{nullptr};
  std::atomic<bool> note_set{false};
};

inline InterruptState& interrupt_state() {
  static InterruptState s;
  return s;
}

inline void put(const char* s) {
  std::size_t n = std::strlen(s), off = 0;
  while (off < n) {
    const ssize_t w = ::write(2, s + off, n - off);
    if (w <= 0) return;
    off += static_cast<std::size_t>(w);
  }
}

inline void put_number(std::size_t v) {
  char b[24];
  int i = 23;
  b[i] = '\0';
  do {
    b[--i] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0 && i > 0);
  put(b + i);
}

inline void copy_bounded(char* dst, std::size_t cap, const std::string& s) {
  const std::size_t n = s.size() < cap - 1 ? s.size() : cap - 1;
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

inline void on_interrupt(int sig) {
  InterruptState& s = interrupt_state();
  for (int i = 0; i < kTempSlots; ++i)
    if (s.used[i].load()) ::unlink(s.temps[i]);
  if (::isatty(2)) put("\n");  // end a progress line
  put(sig == SIGINT ? "vlmfig: interrupted (SIGINT)" : "vlmfig: interrupted (SIGTERM)");
  if (s.note_set.load()) {
    put(s.head);
    if (const auto* c = s.counter.load()) put_number(c->load());
    put(s.tail);
  } else {
    put("; no output written\n");
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // delivered when the handler returns: the default action (exit status 128 + sig)
}

}  // namespace detail

// Idempotent; called by every Output.
inline void install_interrupt_cleanup() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = detail::on_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sa.sa_flags = 0;
    for (int sig : {SIGINT, SIGTERM}) {
      struct sigaction old {};
      // A signal ignored by the parent (nohup, `cmd &` in a script) stays ignored.
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
      ::sigaction(sig, &sa, nullptr);
    }
    return true;
  }();
  (void)installed;
}

// Slot of a temporary the handler must remove (-1: no slot free).
inline int remember_temporary(const std::string& path) {
  auto& s = detail::interrupt_state();
  for (int i = 0; i < detail::kTempSlots; ++i) {
    if (s.used[i].load()) continue;
    detail::copy_bounded(s.temps[i], detail::kPathMax, path);
    s.used[i].store(true);
    return i;
  }
  return -1;
}
inline void forget_temporary(int slot) noexcept {
  if (slot >= 0 && slot < detail::kTempSlots) detail::interrupt_state().used[slot].store(false);
}

// What the interrupt line says after "vlmfig: interrupted (SIGINT)": head,
// the value of *counter (if given) at the moment of the signal, then tail
// (ends with a newline).
inline void set_interrupt_note(const std::string& head, const std::atomic<std::size_t>* counter,
                               const std::string& tail) {
  auto& s = detail::interrupt_state();
  s.note_set.store(false);
  detail::copy_bounded(s.head, sizeof s.head, head);
  detail::copy_bounded(s.tail, sizeof s.tail, tail);
  s.counter.store(counter);
  s.note_set.store(true);
}
inline void clear_interrupt_note() {
  auto& s = detail::interrupt_state();
  s.note_set.store(false);
  s.counter.store(nullptr);
}

}  // namespace vlmfig::cli
