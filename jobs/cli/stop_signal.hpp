// SIGTERM and SIGUSR1 ask a running job to checkpoint and stop (SLURM sends them before a time
// limit or a requeue). The handler only sets a flag: a process-wide flag is the one piece of
// mutable global state the program has, because a signal handler can reach nothing else.
#pragma once

#include <atomic>
#include <string>

namespace benthic {

// What a second signal does once a first one asked to stop.
enum class SecondSignal {
  noted,      // nothing more (MPI workers: stopping is the master's decision)
  exits_now,  // _exit(128 + signal) after printing the message of set_exit_message()
};

// Installs the handlers for SIGTERM, SIGUSR1 and SIGINT.
void install_stop_signals(SecondSignal second = SecondSignal::noted);
// True once one of them arrived; the signal's number, or 0.
bool stop_requested();
int stop_signal();
// The flag the handler sets, for loops that poll it directly (EvaluationBudget::stop).
const std::atomic<bool>* stop_flag();
// The line printed when a second signal ends the process at once (the handler can only write
// text prepared beforehand); truncated to 511 bytes.
void set_exit_message(const std::string& line);

}  // namespace benthic
