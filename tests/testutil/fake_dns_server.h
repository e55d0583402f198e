#ifndef GYROCOMP_TESTS_TESTUTIL_FAKE_DNS_SERVER_H_
#define GYROCOMP_TESTS_TESTUTIL_FAKE_DNS_SERVER_H_

// A DNS server on 127.0.0.1 (UDP, a free port) that answers every A query
// with the same addresses, rotated by one per query as round-robin DNS
// does, and every other query (AAAA, SRV, TXT) with no records, so a test
// can give a client a real DNS name that resolves to several addresses
// without touching the machine's resolver:
//
//   FakeDnsServer dns({"127.0.0.1", "127.0.0.2", "127.0.0.3"});
//   target = "dns://127.0.0.1:" + port + "/fleet.test:50051";  // gRPC c-ares
//
// Counts the A queries it answered.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace gyrocomp::testing {

class FakeDnsServer {
 public:
  explicit FakeDnsServer(std::vector<std::string> ipv4_addresses)
      : addresses_(std::move(ipv4_addresses)) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof(addr);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this] { Serve(); });
  }
  ~FakeDnsServer() {
    stopping_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  FakeDnsServer(const FakeDnsServer&) = delete;
  FakeDnsServer& operator=(const FakeDnsServer&) = delete;

  int port() const { return port_; }  // 0 when it could not bind
  int a_queries() const { return a_queries_; }

 private:
  static void Put16(std::string* out, std::uint16_t v) {
    out->push_back(static_cast<char>(v >> 8));
    out->push_back(static_cast<char>(v & 0xff));
  }

  // The answer to `query`, or empty for a packet that is not a query.
  std::string Answer(const std::string& query) {
    if (query.size() < 12) return "";
    // Skip the question name (labels up to a zero byte), then QTYPE, QCLASS.
    std::size_t at = 12;
    while (at < query.size() && query[at] != 0) at += 1 + static_cast<unsigned char>(query[at]);
    if (at + 5 > query.size()) return "";
    const std::size_t question_end = at + 5;
    const std::uint16_t qtype =
        static_cast<std::uint16_t>((static_cast<unsigned char>(query[at + 1]) << 8) |
                                   static_cast<unsigned char>(query[at + 2]));
    const bool a = qtype == 1;
    const int rotation = a ? a_queries_++ : 0;
    std::string out = query.substr(0, 2);  // the id
    // QR, opcode 0, RD as asked; RA, NOERROR.
    out.push_back(static_cast<char>(0x80 | (query[2] & 0x01)));
    out.push_back(static_cast<char>(0x80));
    Put16(&out, 1);
    Put16(&out, a ? static_cast<std::uint16_t>(addresses_.size()) : 0);
    Put16(&out, 0);
    Put16(&out, 0);
    out.append(query, 12, question_end - 12);
    if (!a) return out;
    for (std::size_t k = 0; k < addresses_.size(); ++k) {
      const std::string& address = addresses_[(k + rotation) % addresses_.size()];
      in_addr ip{};
      ::inet_pton(AF_INET, address.c_str(), &ip);
      Put16(&out, 0xc00c);  // the name: a pointer to the question's
      Put16(&out, 1);       // A
      Put16(&out, 1);       // IN
      Put16(&out, 0);       // TTL, high half
      Put16(&out, 1);       // TTL 1 s
      Put16(&out, 4);
      out.append(reinterpret_cast<const char*>(&ip), 4);
    }
    return out;
  }

  void Serve() {
    char buf[1500];
    while (!stopping_) {
      pollfd p = {fd_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      sockaddr_in from{};
      socklen_t len = sizeof(from);
      const ssize_t n =
          ::recvfrom(fd_, buf, sizeof(buf), 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n <= 0) continue;
      const std::string reply = Answer(std::string(buf, static_cast<std::size_t>(n)));
      if (reply.empty()) continue;
      ::sendto(fd_, reply.data(), reply.size(), 0, reinterpret_cast<sockaddr*>(&from), len);
    }
  }

  const std::vector<std::string> addresses_;
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> a_queries_{0};
  std::thread thread_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_FAKE_DNS_SERVER_H_
