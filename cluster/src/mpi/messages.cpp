#include "messages.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <stdexcept>
#include <thread>

namespace hydroride::cluster::mpi {

namespace {

// MPI counts bytes in an int.
int message_size(const std::vector<char>& bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("cluster: a message of " + std::to_string(bytes.size()) +
                             " bytes exceeds MPI's 2 GiB count (a smaller batch or a shorter road)");
  return static_cast<int>(bytes.size());
}

}  // namespace

void send(const std::vector<char>& bytes, int rank, int tag) {
  MPI_Send(bytes.data(), message_size(bytes), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

void Outbox::post(std::vector<char> bytes, int rank, int tag) {
  const int size = message_size(bytes);
  Pending& pending = pending_.emplace_back();
  pending.bytes = std::move(bytes);
  MPI_Isend(pending.bytes.data(), size, MPI_BYTE, rank, tag, MPI_COMM_WORLD, &pending.request);
}

void Outbox::progress() {
  pending_.remove_if([](Pending& pending) {
    int done = 0;
    MPI_Test(&pending.request, &done, MPI_STATUS_IGNORE);
    return done != 0;
  });
}

void Outbox::drain() {
  auto pause = std::chrono::microseconds(20);
  for (progress(); !pending_.empty(); progress()) {
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(500));
  }
}

std::optional<Message> try_receive(int source, int tag) {
  int waiting = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &waiting, &status);
  if (!waiting) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  Message message;
  message.source = status.MPI_SOURCE;
  message.tag = status.MPI_TAG;
  message.bytes.resize(static_cast<std::size_t>(size));
  MPI_Recv(message.bytes.data(), size, MPI_BYTE, message.source, message.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return message;
}

Message receive(int source, int tag, Outbox* outbox) {
  auto pause = std::chrono::microseconds(20);
  for (;;) {
    if (auto message = try_receive(source, tag)) return std::move(*message);
    if (outbox) outbox->progress();
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(500));
  }
}

}  // namespace hydroride::cluster::mpi
