#include "ltt/run/mpi_transport.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "ltt/core/error.h"

namespace ltt::mpi {

int Rank(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int Size(MPI_Comm comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

void SendBytes(MPI_Comm comm, const std::string& bytes, int dest, int tag) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    throw Error("message of " + std::to_string(bytes.size()) + " bytes is too large for MPI");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, comm);
}

Message Receive(MPI_Comm comm, int source) {
  // Open MPI busy-polls inside a blocking receive. Rank 0 waits for results the whole run and
  // idle workers wait out stages with few jobs, so spinning would take cores from the ranks
  // doing the work (ranks are often oversubscribed); polling with a growing nap costs at most
  // a few milliseconds per job instead.
  MPI_Status status;
  auto nap = std::chrono::microseconds(20);
  for (int flag = 0;;) {
    MPI_Iprobe(source, MPI_ANY_TAG, comm, &flag, &status);
    if (flag) break;
    std::this_thread::sleep_for(nap);
    nap = std::min<std::chrono::microseconds>(nap * 2, std::chrono::milliseconds(5));
  }
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, comm, MPI_STATUS_IGNORE);
  return m;
}

void BroadcastString(MPI_Comm comm, std::string& text) {
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  text.resize(static_cast<std::size_t>(length));
  if (length > 0) MPI_Bcast(text.data(), length, MPI_CHAR, 0, comm);
}

void Abort(MPI_Comm comm, const std::string& what) {
  std::fprintf(stderr, "ltt-mpi: error: %s\n", what.c_str());
  std::fflush(stderr);
  MPI_Abort(comm, 2);
  std::abort();  // MPI_Abort does not return; this tells the compiler so
}

}  // namespace ltt::mpi
