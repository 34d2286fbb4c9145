#include "jobs/cli/stop_signal.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>

namespace benthic {
namespace {

// See the header: the only mutable global. The signal's number, and whether one arrived (for
// pollers; a lock-free atomic may be written in a signal handler).
volatile std::sig_atomic_t received = 0;
std::atomic<bool> stopping{false};
static_assert(std::atomic<bool>::is_always_lock_free);
// Written before the handlers can use them (install_stop_signals, set_exit_message), then only
// read by the handler.
volatile std::sig_atomic_t exit_on_second = 0;
char exit_message[512] = "benthic: second stop signal: exiting at once\n";
volatile std::sig_atomic_t exit_message_length = 0;

extern "C" void on_stop_signal(int signal) {
  if (received != 0 && exit_on_second) {
    // Everything stored is written atomically or through the run files' mirrors, so ending here
    // leaves what a kill -9 leaves: the experiment resumes from its checkpoints.
    const ssize_t written = write(STDERR_FILENO, exit_message, exit_message_length);
    (void)written;
    _exit(128 + signal);
  }
  received = signal;
  stopping.store(true, std::memory_order_relaxed);
}

}  // namespace

void install_stop_signals(SecondSignal second) {
  if (exit_message_length == 0) exit_message_length = std::strlen(exit_message);
  exit_on_second = second == SecondSignal::exits_now ? 1 : 0;
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGUSR1, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
}

bool stop_requested() {
  return stopping.load(std::memory_order_relaxed);
}
int stop_signal() {
  return received;
}
const std::atomic<bool>* stop_flag() {
  return &stopping;
}

void set_exit_message(const std::string& line) {
  exit_message_length = 0;  // a signal meanwhile prints nothing rather than half a message
  const std::size_t n = std::min(line.size() + 1, sizeof exit_message - 1);
  std::memcpy(exit_message, line.data(), n - 1);
  exit_message[n - 1] = '\n';
  exit_message_length = static_cast<std::sig_atomic_t>(n);
}

}  // namespace benthic
