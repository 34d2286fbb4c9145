// SIGTERM and SIGUSR1 ask a running job to checkpoint and stop (SLURM sends them before a time
// limit or a requeue). The handler only sets a flag: a process-wide flag is the one piece of
// mutable global state the program has, because a signal handler can reach nothing else.
#pragma once

namespace benthic {

// Installs the handlers for SIGTERM, SIGUSR1 and SIGINT.
void install_stop_signals();
// True once one of them arrived; the signal's number, or 0.
bool stop_requested();
int stop_signal();

}  // namespace benthic
