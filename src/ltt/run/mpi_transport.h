// The few MPI calls ltt-mpi makes, wrapped for byte strings: send, wait, receive, broadcast,
// and the abort of last resort. Kept apart so the runner reads as a protocol, not as MPI.
#pragma once

#include <mpi.h>

#include <string>

namespace ltt::mpi {

int Rank(MPI_Comm comm);
int Size(MPI_Comm comm);

void SendBytes(MPI_Comm comm, const std::string& bytes, int dest, int tag);

// Waits for the next message from `source` (or MPI_ANY_SOURCE) and receives it whole.
struct Message {
  int source = 0, tag = 0;
  std::string bytes;
};
Message Receive(MPI_Comm comm, int source);

// Rank 0's `text` on every rank.
void BroadcastString(MPI_Comm comm, std::string& text);

// Prints "ltt-mpi: error: <what>" on this rank and ends every rank of the job with exit code 2.
[[noreturn]] void Abort(MPI_Comm comm, const std::string& what);

}  // namespace ltt::mpi
