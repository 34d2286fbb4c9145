#include "jobs/farm/mpi_session.hpp"

#include <algorithm>
#include <chrono>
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

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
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

void Outbox::post(int destination, MessageKind kind, std::string body) {
  Sending& message = sending_.emplace_back(Sending{MPI_REQUEST_NULL, std::move(body)});
  MPI_Isend(message.body.data(), static_cast<int>(message.body.size()), MPI_BYTE, destination,
            static_cast<int>(kind), comm_, &message.request);
}

void Outbox::collect() {
  std::erase_if(sending_, [](Sending& message) {
    int taken = 0;
    MPI_Test(&message.request, &taken, MPI_STATUS_IGNORE);
    return taken != 0;
  });
}

void Outbox::flush() {
  PollPause pause;
  for (collect(); !sending_.empty(); collect()) pause();
}

void send_message(MPI_Comm comm, int destination, MessageKind kind, std::string body) {
  Outbox outbox(comm);
  outbox.post(destination, kind, std::move(body));
}

namespace {

// One matched probe, and the message received when one has arrived: the message probed is the
// one received, whoever else sends meanwhile.
std::optional<ReceivedMessage> receive_arrived(MPI_Comm comm, int source, int tag) {
  MPI_Message matched;
  MPI_Status status;
  int arrived = 0;
  MPI_Improbe(source, tag, comm, &arrived, &matched, &status);
  if (!arrived) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  ReceivedMessage message{status.MPI_SOURCE, status.MPI_TAG, std::string(size, '\0')};
  MPI_Mrecv(message.body.data(), size, MPI_BYTE, &matched, MPI_STATUS_IGNORE);
  return message;
}

}  // namespace

std::optional<ReceivedMessage> receive_if_arrived(MPI_Comm comm, int source, MessageKind kind) {
  return receive_arrived(comm, source, static_cast<int>(kind));
}

std::optional<ReceivedMessage> wait_for_message(MPI_Comm comm, int source,
                                                std::optional<MessageKind> kind,
                                                const std::function<bool()>& give_up) {
  const int tag = kind ? static_cast<int>(*kind) : MPI_ANY_TAG;
  PollPause pause;
  for (;;) {
    if (give_up()) return std::nullopt;
    if (std::optional<ReceivedMessage> message = receive_arrived(comm, source, tag)) return message;
    pause();
  }
}

}  // namespace benthic
