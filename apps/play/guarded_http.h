// cpp-httplib's server with the limits it lacks (Debian 12 ships 0.11.4): it serves each
// connection on a worker thread, and left alone a client that sends slowly keeps that thread
// as long as a byte arrives every read timeout, a chunked or compressed body grows without
// bound (payload_max_length caps only a Content-Length), and a fixed pool of workers lets a
// few slow clients stall everyone else. Here every connection reads through a stream that
//   - gives a request `request_timeout` from its first byte to its last (a slow or stalled
//     client's request fails then, and its connection is closed),
//   - reads at most `max_request_bytes` per request (request line, headers and body
//     together, however the body is framed: chunked too), and
//   - waits at most `keep_alive` for the next request on a kept-alive connection;
// and the workers are a pool that starts a thread whenever no idle one is waiting, up to
// `max_threads`, so that clients busy elsewhere never hold up a new one.
// Used only by play_server.cc (httplib's header stays out of the others).
#pragma once

#include <httplib.h>

#include <chrono>
#include <cstddef>

namespace ltt::play {

struct ConnectionLimits {
  std::chrono::milliseconds read_timeout{2000};     // the longest wait for any next byte
  std::chrono::milliseconds request_timeout{5000};  // a whole request, first byte to last
  std::chrono::milliseconds write_timeout{5000};    // a whole answer
  std::chrono::milliseconds keep_alive{5000};       // idle between requests
  std::size_t max_request_bytes = 64 * 1024;        // request line, headers and body
  std::size_t max_threads = 256;                    // workers at most
};

// What the request being served on this thread ran into (for the error handler), and a way
// for a handler to ask that its connection be closed once answered.
struct ConnectionState {
  bool over_limit = false;  // more than max_request_bytes: the answer is 413
  bool timed_out = false;   // request_timeout or read_timeout passed: the answer is 408
  bool close = false;       // close after this answer (some of the request is unread)
};
// The state of the connection this thread serves; null outside a GuardedServer's worker.
ConnectionState* CurrentConnection();

class GuardedServer : public httplib::Server {
 public:
  explicit GuardedServer(ConnectionLimits limits);

 private:
  // replaces httplib's own loop over a connection's requests (a private virtual of
  // httplib::Server, made to be replaced: its SSL server does so)
  bool process_and_close_socket(socket_t sock) override;

  ConnectionLimits limits_;
};

}  // namespace ltt::play
