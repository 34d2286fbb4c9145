// This process's MPI: the session that initialises and finalises MPI (only main() opens one,
// when a launcher started the process), and how the farm's messages travel on a
// communicator — point to point, without ever spinning on a core while waiting (docs/mpi-farm.md).
#pragma once

#include <mpi.h>

#include <functional>
#include <list>
#include <optional>
#include <string>

#include "io/messages.hpp"

namespace benthic {

// MPI_Init_thread on construction, MPI_Finalize on destruction. Only the main thread calls MPI
// (MPI_THREAD_FUNNELED). The session names no communicator: main() chooses the one the farm
// works on and hands it down (LAMMPS passes its own everywhere), so that a test can run two
// farms side by side on the halves of a split one.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// True between a session's MPI_Init_thread and its MPI_Finalize.
bool mpi_is_active();

// The rank of this process in `comm`, and the number of processes in it.
int rank_in(MPI_Comm comm);
int size_of(MPI_Comm comm);

// Rank 0 of the farm's communicator runs the genetic algorithm; every other rank is a worker.
inline constexpr int kMasterRank = 0;

// A message as received: who sent it, its kind (MPI tag) and its body.
struct ReceivedMessage {
  int source = 0;
  int tag = 0;
  std::string body;
};

// Messages on their way: sent without waiting for their receivers, each body kept until MPI is
// done with it. A message larger than MPI's eager limit (4 kB for Open MPI's shared memory) is
// only taken when its receiver looks for it, which a worker does between evaluations: the master
// posts its tasks here, so that a task for a busy worker never holds up the others.
class Outbox {
 public:
  explicit Outbox(MPI_Comm comm) : comm_(comm) {}
  // Waits until every message is taken.
  ~Outbox() { flush(); }
  Outbox(const Outbox&) = delete;
  Outbox& operator=(const Outbox&) = delete;

  void post(int destination, MessageKind kind, std::string body);
  // Forgets the messages that were taken (and lets MPI make progress on the others).
  void collect();
  // Waits, sleeping between polls, until every message is taken.
  void flush();
  std::size_t pending() const { return sending_.size(); }

 private:
  struct Sending {
    MPI_Request request = MPI_REQUEST_NULL;
    std::string body;  // a list node never moves, so MPI may keep pointing into it
  };
  MPI_Comm comm_;
  std::list<Sending> sending_;
};

// Sends `body` as a message of `kind`; returns once it is taken, sleeping (not spinning) while a
// large message waits for its receiver.
void send_message(MPI_Comm comm, int destination, MessageKind kind, std::string body);

// Waits for the next message from `source` (MPI_ANY_SOURCE: anyone), of `kind` or of any kind,
// and receives it. It polls with MPI_Iprobe and sleeps between polls (50 us growing to 1 ms), so
// that a waiting rank leaves the cores to the ranks that compute, even on an oversubscribed
// node; `give_up()` is asked before every poll, and nullopt returned as soon as it says true.
// The next message from `source` of `kind` when one has arrived; nullopt at once otherwise.
std::optional<ReceivedMessage> receive_if_arrived(MPI_Comm comm, int source, MessageKind kind);

std::optional<ReceivedMessage> wait_for_message(
    MPI_Comm comm, int source, std::optional<MessageKind> kind,
    const std::function<bool()>& give_up = [] { return false; });

}  // namespace benthic
