// The messages between rank 0 and the workers, and how they are waited for. Every
// message is a byte buffer of the codec; the tag says what it holds:
//   scenario  0 -> w  id, scenario (with its road): sent once per worker, then cached
//   cell      0 -> w  cell id, scenario id, threads, kind (simulated, or spectral followed
//                     by the road spectrum), candidates
//   result    w -> 0  cell id, outcome, busy seconds, then the results or the error text
//   stop      0 -> w  the exit code the worker ends with
// MPI keeps the order of messages between two ranks, so a scenario sent before a cell
// arrives before it.
#pragma once

#include <mpi.h>

#include <list>
#include <optional>
#include <vector>

namespace hydroride::cluster::mpi {

enum Tag : int { kScenarioTag = 1, kCellTag = 2, kResultTag = 3, kStopTag = 4 };

// What a cell runs (cell_executor.hpp's run_cell).
enum CellKind : int { kSimulatedCell = 0, kSpectralCell = 1 };

// What a result message says about its cell.
enum Outcome : int { kRan = 0, kInputError = 1, kInternalError = 2 };

struct Message {
  int source = -1, tag = -1;
  std::vector<char> bytes;
};

void send(const std::vector<char>& bytes, int rank, int tag);

// Sends that return at once and complete while the sender goes on (a cell queued behind
// the one a worker is running, a scenario on its way): each buffer is kept until MPI is
// done with it.
class Outbox {
 public:
  Outbox() = default;
  Outbox(const Outbox&) = delete;
  Outbox& operator=(const Outbox&) = delete;
  ~Outbox() { drain(); }
  void post(std::vector<char> bytes, int rank, int tag);
  // Lets MPI move the sends on and frees the buffers of those that completed.
  void progress();
  // Waits for every send.
  void drain();

 private:
  struct Pending {
    std::vector<char> bytes;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Pending> pending_;  // a list: MPI holds the addresses of the request and the bytes
};
// A message from `source` with `tag` (MPI_ANY_SOURCE, MPI_ANY_TAG allowed) if one is
// waiting.
std::optional<Message> try_receive(int source, int tag);
// Waits for one. Polls and sleeps between polls (20 us growing to 0.5 ms) rather than
// blocking in MPI, whose wait spins a core that the ranks' own threads need; `outbox`
// (if any) is moved on between polls.
Message receive(int source, int tag, Outbox* outbox = nullptr);

}  // namespace hydroride::cluster::mpi
