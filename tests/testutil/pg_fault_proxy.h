#ifndef GYROCOMP_TESTS_TESTUTIL_PG_FAULT_PROXY_H_
#define GYROCOMP_TESTS_TESTUTIL_PG_FAULT_PROXY_H_

// A TCP proxy between a PostgreSQL client and server (both on 127.0.0.1)
// that breaks one connection at a chosen point of the frontend protocol, for
// testing what a client does when the network fails mid-transaction:
//
//   kDropCommitReply: forwards a simple-query "COMMIT", waits until the
//     server has answered it (so the transaction did commit), then closes
//     the client's side without passing the answer on: a lost COMMIT reply.
//   kDropInTransaction: after forwarding a simple-query "BEGIN", closes both
//     sides at the client's next message, before forwarding it: the server
//     rolls the transaction back.
//
// Each Arm() breaks the next matching connection once; the others are
// forwarded untouched. SetDown(true) is an outage: every open connection is
// closed (within 0.1 s) and new ones are closed as soon as they arrive,
// until SetDown(false). Understands the startup packets (SSLRequest,
// GSSENCRequest, StartupMessage) and then typed messages (one type byte and
// a 32-bit big-endian length that counts itself).

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gyrocomp::testing {

class PgFaultProxy {
 public:
  enum class Fault { kNone, kDropCommitReply, kDropInTransaction };

  // Listens on 127.0.0.1 (any free port) and forwards to 127.0.0.1:upstream.
  explicit PgFaultProxy(int upstream_port) : upstream_port_(upstream_port) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr = Loopback(0);
    socklen_t len = sizeof(addr);
    if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::listen(listen_fd_, 64) != 0 ||
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
      ::close(listen_fd_);
      listen_fd_ = -1;
      return;
    }
    port_ = ntohs(addr.sin_port);
    acceptor_ = std::thread([this] { AcceptLoop(); });
  }
  ~PgFaultProxy() {
    stopping_ = true;
    if (listen_fd_ >= 0) ::shutdown(listen_fd_, SHUT_RDWR);
    if (acceptor_.joinable()) acceptor_.join();
    if (listen_fd_ >= 0) ::close(listen_fd_);
    std::lock_guard<std::mutex> lock(mu_);
    for (std::thread& t : pumps_) t.join();
  }
  PgFaultProxy(const PgFaultProxy&) = delete;
  PgFaultProxy& operator=(const PgFaultProxy&) = delete;

  int port() const { return port_; }  // 0 when it could not listen
  // Breaks the next connection that reaches the fault's point.
  void Arm(Fault fault) {
    faults_done_ = 0;
    fault_ = fault;
  }
  // An outage (above) while `down`.
  void SetDown(bool down) { down_ = down; }
  // How many connections were broken since the last Arm().
  int faults_done() const { return faults_done_; }

 private:
  static sockaddr_in Loopback(int port) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    return addr;
  }
  static bool SendAll(int fd, const char* data, std::size_t n) {
    while (n > 0) {
      const ssize_t sent = ::send(fd, data, n, MSG_NOSIGNAL);
      if (sent <= 0) return false;
      data += sent;
      n -= static_cast<std::size_t>(sent);
    }
    return true;
  }
  static std::uint32_t BigEndian32(const char* p) {
    std::uint32_t v = 0;
    std::memcpy(&v, p, 4);
    return ntohl(v);
  }

  void AcceptLoop() {
    while (!stopping_) {
      const int client = ::accept(listen_fd_, nullptr, nullptr);
      if (client < 0) return;
      if (down_) {
        ::close(client);
        continue;
      }
      const int server = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in addr = Loopback(upstream_port_);
      if (::connect(server, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
        ::close(server);
        ::close(client);
        continue;
      }
      std::lock_guard<std::mutex> lock(mu_);
      pumps_.emplace_back([this, client, server] { Pump(client, server); });
    }
  }

  // One proxied connection and what the client has sent of it.
  struct Connection {
    int client;
    int server;
    bool started = false;   // past the StartupMessage
    bool in_begin = false;  // BEGIN forwarded, armed for kDropInTransaction
    bool await_commit_reply = false;
    std::string pending;
  };

  // True once, for the connection that takes the armed fault `f`.
  bool Take(Fault f) {
    Fault expected = f;
    return fault_.compare_exchange_strong(expected, Fault::kNone);
  }

  // Consumes whole client messages from `pending` (forwarding them) and
  // returns false when this connection is to be broken now.
  bool ForwardClientMessages(Connection& c) {
    for (;;) {
      const std::size_t header = c.started ? 5 : 4;
      if (c.pending.size() < header) return true;
      const std::size_t length = BigEndian32(c.pending.data() + header - 4);
      const std::size_t total = (c.started ? 1 : 0) + length;
      if (length < 4 || c.pending.size() < total) return true;
      const std::string message = c.pending.substr(0, total);
      c.pending.erase(0, total);
      if (!c.started) {
        // 196608 is protocol 3.0: the StartupMessage; anything else
        // (SSLRequest, GSSENCRequest) comes before it.
        if (length >= 8 && BigEndian32(message.data() + 4) == 196608u) c.started = true;
      } else if (c.in_begin && Take(Fault::kDropInTransaction)) {
        ++faults_done_;
        return false;
      }
      const bool query = c.started && message[0] == 'Q';
      const std::string sql = query ? std::string(message.c_str() + 5) : std::string();
      if (!SendAll(c.server, message.data(), message.size())) return false;
      if (sql == "BEGIN") c.in_begin = true;
      if (sql == "COMMIT" || sql == "ROLLBACK") c.in_begin = false;
      if (sql == "COMMIT" && Take(Fault::kDropCommitReply)) c.await_commit_reply = true;
    }
  }

  void Pump(int client, int server) {
    Connection c{client, server, false, false, false, std::string()};
    char buf[16384];
    bool open = true;
    while (open && !stopping_ && !down_) {
      pollfd fds[2] = {{client, POLLIN, 0}, {server, POLLIN, 0}};
      if (::poll(fds, 2, 100) < 0) break;
      if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
        const ssize_t n = ::recv(client, buf, sizeof(buf), 0);
        if (n <= 0) break;
        c.pending.append(buf, static_cast<std::size_t>(n));
        open = ForwardClientMessages(c);
      }
      if (open && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) {
        const ssize_t n = ::recv(server, buf, sizeof(buf), 0);
        if (n <= 0) break;
        if (c.await_commit_reply) {
          // The server answered the COMMIT: it is durable there. The
          // client never hears of it.
          ++faults_done_;
          break;
        }
        open = SendAll(client, buf, static_cast<std::size_t>(n));
      }
    }
    ::close(client);
    ::close(server);
  }

  const int upstream_port_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> down_{false};
  std::atomic<Fault> fault_{Fault::kNone};
  std::atomic<int> faults_done_{0};
  std::thread acceptor_;
  std::mutex mu_;
  std::vector<std::thread> pumps_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_PG_FAULT_PROXY_H_
