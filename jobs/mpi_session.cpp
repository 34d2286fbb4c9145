#include "jobs/mpi_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

namespace benthic {
namespace {

// A waiting rank polls; the pause between polls grows from `first` to `longest`, so that a quick
// answer is seen within microseconds and a long wait costs about a thousand cheap polls a second.
class PollPause {
 public:
  void operator()() {
    std::this_thread::sleep_for(pause_);
    pause_ = std::min(pause_ * 2, longest);
  }

 private:
  static constexpr std::chrono::microseconds first{50};
  static constexpr std::chrono::microseconds longest{1000};
  std::chrono::microseconds pause_ = first;
};

}  // namespace

bool launched_by_mpi_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  rank_ = rank_in(communicator());
  size_ = size_of(communicator());
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

bool mpi_is_active() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

int rank_in(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int size_of(MPI_Comm comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

void send_message(MPI_Comm comm, int destination, MessageKind kind, const std::string& body) {
  MPI_Request request;
  // MPI_Isend takes a non-const buffer in older MPI bindings; it only reads it.
  MPI_Isend(const_cast<char*>(body.data()), static_cast<int>(body.size()), MPI_BYTE, destination,
            static_cast<int>(kind), comm, &request);
  PollPause pause;
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    pause();
  }
}

std::optional<ReceivedMessage> wait_for_message(MPI_Comm comm, int source,
                                                std::optional<MessageKind> kind,
                                                const std::function<bool()>& give_up) {
  const int tag = kind ? static_cast<int>(*kind) : MPI_ANY_TAG;
  MPI_Message matched;
  MPI_Status status;
  PollPause pause;
  for (int arrived = 0;;) {
    if (give_up()) return std::nullopt;
    // A matched probe: the message probed is the one received, whoever else sends meanwhile.
    MPI_Improbe(source, tag, comm, &arrived, &matched, &status);
    if (arrived) break;
    pause();
  }
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  ReceivedMessage message{status.MPI_SOURCE, status.MPI_TAG, std::string(size, '\0')};
  MPI_Mrecv(message.body.data(), size, MPI_BYTE, &matched, MPI_STATUS_IGNORE);
  return message;
}

}  // namespace benthic
