// The stop signals: the first one only asks to stop (a flag that the evaluation loop polls); a
// second one ends the process at once where the process asked for it (a Ctrl-C that the user
// means), and is only noted in an MPI worker, which the master stops.
#include "jobs/cli/stop_signal.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <string>

namespace benthic {
namespace {

using ::testing::HasSubstr;

struct Ending {
  int status = -1;  // the exit status, -1 when killed by a signal
  std::string err;
};

// `body` run in a child process whose stderr is captured; the child exits 0 after it.
template <class Body>
Ending in_child(Body body) {
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipe_ends[1], STDERR_FILENO);
    close(pipe_ends[0]);
    body();
    _exit(0);
  }
  close(pipe_ends[1]);
  std::string err;
  char buffer[512];
  for (ssize_t n; (n = read(pipe_ends[0], buffer, sizeof buffer)) > 0;) err.append(buffer, n);
  close(pipe_ends[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

TEST(StopSignal, TheFirstSignalOnlySetsTheFlagThatTheEvaluationPolls) {
  const Ending e = in_child([] {
    install_stop_signals(SecondSignal::exits_now);
    if (stop_requested() || stop_flag()->load()) _exit(3);
    std::raise(SIGUSR1);
    if (!stop_requested() || stop_signal() != SIGUSR1 || !stop_flag()->load()) _exit(4);
  });
  EXPECT_EQ(e.status, 0);
  EXPECT_EQ(e.err, "");
}

TEST(StopSignal, ASecondSignalExitsAtOnceWithTheMessageWhereAsked) {
  const Ending e = in_child([] {
    set_exit_message("benthic: second stop signal: continue with `benthic resume DIR`");
    install_stop_signals(SecondSignal::exits_now);
    std::raise(SIGINT);
    std::raise(SIGINT);
    _exit(5);  // not reached
  });
  EXPECT_EQ(e.status, 128 + SIGINT);
  EXPECT_EQ(e.err, "benthic: second stop signal: continue with `benthic resume DIR`\n");
}

TEST(StopSignal, AWorkerOnlyNotesASecondSignal) {
  const Ending e = in_child([] {
    install_stop_signals(SecondSignal::noted);
    std::raise(SIGTERM);
    std::raise(SIGTERM);
    if (stop_signal() != SIGTERM) _exit(6);
  });
  EXPECT_EQ(e.status, 0);
}

}  // namespace
}  // namespace benthic
