#include "play/guarded_http.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace ltt::play {
namespace {

using Clock = std::chrono::steady_clock;

thread_local ConnectionState* current_connection = nullptr;

// Waits until `sock` has `events` or `deadline` passes (in slices of at most 100 ms, so a
// stopping server is noticed); false on timeout, on an error, or once `stop` says so.
bool WaitFor(int sock, short events, Clock::time_point deadline,
             const std::function<bool()>& stop = {}) {
  for (;;) {
    const auto now = Clock::now();
    if (now >= deadline || (stop && stop())) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
    pollfd p{sock, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::clamp<long long>(left.count(), 1, 100)));
    if (n > 0) return true;
    if (n < 0 && errno != EINTR) return false;
  }
}

void IpAndPort(const sockaddr_storage& addr, socklen_t len, std::string& ip, int& port) {
  std::array<char, NI_MAXHOST> host{};
  if (getnameinfo(reinterpret_cast<const sockaddr*>(&addr), len, host.data(),
                  static_cast<socklen_t>(host.size()), nullptr, 0, NI_NUMERICHOST) == 0)
    ip = host.data();
  if (addr.ss_family == AF_INET)
    port = ntohs(reinterpret_cast<const sockaddr_in&>(addr).sin_port);
  else if (addr.ss_family == AF_INET6)
    port = ntohs(reinterpret_cast<const sockaddr_in6&>(addr).sin6_port);
}

// One connection's bytes, under the limits.
class GuardedStream : public httplib::Stream {
 public:
  GuardedStream(int sock, const ConnectionLimits& limits) : sock_(sock), limits_(limits) {}

  // A new request begins: its clock and its byte count start again.
  void StartRequest() {
    read_deadline_ = Clock::now() + limits_.request_timeout;
    write_deadline_.reset();
    consumed_ = 0;
    state_ = ConnectionState{};
  }
  // Waits for the first byte of the next request: false when none comes within keep_alive,
  // the peer closed, or `stop` says the server stops.
  bool WaitForRequest(const std::function<bool()>& stop) {
    if (pos_ < len_) return true;
    return WaitFor(sock_, POLLIN, Clock::now() + limits_.keep_alive, stop);
  }
  ConnectionState& state() { return state_; }

  bool is_readable() const override {
    if (pos_ < len_) return true;
    return WaitFor(sock_, POLLIN, ReadBy());
  }
  bool is_writable() const override { return WaitFor(sock_, POLLOUT, WriteBy()); }

  ssize_t read(char* ptr, size_t size) override {
    if (consumed_ >= limits_.max_request_bytes) {
      state_.over_limit = true;
      return -1;
    }
    if (pos_ == len_) {
      if (!WaitFor(sock_, POLLIN, ReadBy())) {
        state_.timed_out = true;
        return -1;
      }
      ssize_t n;
      do {
        n = ::recv(sock_, buffer_.data(), buffer_.size(), 0);
      } while (n < 0 && errno == EINTR);
      if (n <= 0) return n;
      pos_ = 0;
      len_ = static_cast<std::size_t>(n);
    }
    const std::size_t n = std::min({size, len_ - pos_, limits_.max_request_bytes - consumed_});
    std::copy_n(buffer_.data() + pos_, n, ptr);
    pos_ += n;
    consumed_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!write_deadline_) write_deadline_ = Clock::now() + limits_.write_timeout;
    if (!is_writable()) return -1;
    ssize_t n;
    do {
      n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    return n;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    if (getpeername(sock_, reinterpret_cast<sockaddr*>(&addr), &len) == 0)
      IpAndPort(addr, len, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    if (getsockname(sock_, reinterpret_cast<sockaddr*>(&addr), &len) == 0)
      IpAndPort(addr, len, ip, port);
  }
  socket_t socket() const override { return sock_; }

 private:
  // the next byte must come within read_timeout, and the request end by its deadline
  Clock::time_point ReadBy() const {
    return std::min(Clock::now() + limits_.read_timeout, read_deadline_);
  }
  Clock::time_point WriteBy() const {
    return write_deadline_ ? *write_deadline_ : Clock::now() + limits_.write_timeout;
  }

  int sock_;
  ConnectionLimits limits_;
  Clock::time_point read_deadline_ = Clock::now();
  std::optional<Clock::time_point> write_deadline_;
  std::size_t consumed_ = 0;
  std::array<char, 4096> buffer_{};
  std::size_t pos_ = 0, len_ = 0;
  ConnectionState state_;
};

// Workers for connections: a new thread whenever a connection would otherwise wait for one
// (up to `most`); threads stay until the pool shuts down.
class GrowingPool : public httplib::TaskQueue {
 public:
  explicit GrowingPool(std::size_t most) : most_(std::max<std::size_t>(most, 1)) {}
  ~GrowingPool() override = default;

  void enqueue(std::function<void()> fn) override {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(fn));
      if (jobs_.size() > idle_ && threads_.size() < most_)
        threads_.emplace_back([this] { Work(); });
    }
    ready_.notify_one();
  }

  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    ready_.notify_all();
    // no thread is added once stopping_ is set
    for (std::thread& t : threads_) t.join();
  }

 private:
  void Work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock lock(mutex_);
        ++idle_;
        ready_.wait(lock, [this] { return !jobs_.empty() || stopping_; });
        --idle_;
        if (jobs_.empty()) return;  // stopping, nothing left
        fn = std::move(jobs_.front());
        jobs_.pop_front();
      }
      fn();
    }
  }

  const std::size_t most_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  std::vector<std::thread> threads_;
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

// Closing a socket with unread bytes resets the connection, and the client may lose the
// answer already sent: say the answer is complete (FIN), then read and drop what the
// client still sends, for a moment and a few hundred KiB at most.
void LingerBeforeClose(int sock) {
  ::shutdown(sock, SHUT_WR);
  const auto until = Clock::now() + std::chrono::milliseconds(500);
  std::array<char, 16384> sink{};
  std::size_t dropped = 0;
  while (dropped < (std::size_t{256} << 10) && WaitFor(sock, POLLIN, until)) {
    const ssize_t n = ::recv(sock, sink.data(), sink.size(), 0);
    if (n <= 0) break;
    dropped += static_cast<std::size_t>(n);
  }
}

}  // namespace

ConnectionState* CurrentConnection() { return current_connection; }

GuardedServer::GuardedServer(ConnectionLimits limits) : limits_(limits) {
  const std::size_t most = limits_.max_threads;
  new_task_queue = [most] { return new GrowingPool(most); };
  // what httplib itself still applies (SO_RCVTIMEO and SO_SNDTIMEO of accepted sockets)
  const auto seconds = [](std::chrono::milliseconds ms) {
    return std::max<time_t>(1, static_cast<time_t>((ms.count() + 999) / 1000));
  };
  set_read_timeout(seconds(limits_.read_timeout));
  set_write_timeout(seconds(limits_.write_timeout));
  set_keep_alive_timeout(seconds(limits_.keep_alive));
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  GuardedStream stream(sock, limits_);
  const auto stopping = [this] { return svr_sock_ == INVALID_SOCKET; };
  bool ok = false;
  for (std::size_t left = keep_alive_max_count_; left > 0; --left) {
    if (!stream.WaitForRequest(stopping)) break;
    stream.StartRequest();
    current_connection = &stream.state();
    bool closed = false;
    ok = process_request(stream, left == 1, closed, nullptr);
    current_connection = nullptr;
    const ConnectionState& s = stream.state();
    if (!ok || closed || s.over_limit || s.timed_out || s.close) {
      if (s.over_limit || s.close) LingerBeforeClose(sock);
      break;
    }
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace ltt::play
