#include "app/stop_signals.h"

#include <csignal>

namespace vw::app {
namespace {

constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGHUP};

std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the handler may only touch lock-free atomics");

// Only async-signal-safe calls: a lock-free store and sigaction.
void on_stop_signal(int signal_number) {
  int none = 0;
  received.compare_exchange_strong(none, signal_number);
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  for (const int s : kStopSignals) sigaction(s, &default_action, nullptr);
}

}  // namespace

void install_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // SUMO's and the sockets' calls go on as if nothing happened; the run loop looks at the flag.
  // The handler puts the default action back: a second signal ends the process.
  action.sa_flags = SA_RESTART;
  for (const int s : kStopSignals) sigaction(s, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

const std::atomic<int>& stop_signal() { return received; }

}  // namespace vw::app
