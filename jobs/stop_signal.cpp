#include "jobs/stop_signal.hpp"

#include <csignal>

namespace benthic {
namespace {

volatile std::sig_atomic_t received = 0;  // see the header: the only mutable global

extern "C" void on_stop_signal(int signal) {
  received = signal;
}

}  // namespace

void install_stop_signals() {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGUSR1, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
}

bool stop_requested() {
  return received != 0;
}
int stop_signal() {
  return received;
}

}  // namespace benthic
