#pragma once
// A bound IPv4 UDP socket (POSIX): receive with a poll timeout into a bounded buffer, send to an
// address. Numeric addresses only ("127.0.0.1"): nothing is resolved. Errors throw io::IoError.
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <netinet/in.h>

namespace seahold::sitl {

struct Endpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
  std::string text() const { return host + ":" + std::to_string(port); }
};

/// "HOST:PORT" with a numeric IPv4 host and a port 1..65535; nullopt otherwise.
std::optional<Endpoint> parseEndpoint(const std::string& text);

struct Datagram {
  std::size_t size = 0;       ///< the datagram's real length (may exceed the buffer: truncated)
  sockaddr_in from{};
};

class UdpSocket {
 public:
  /// Binds host:port (port 0: an ephemeral port, see port()).
  explicit UdpSocket(const Endpoint& bind_to);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  std::uint16_t port() const;
  /// Waits up to timeout for one datagram, copied into buffer (at most its size). nullopt on
  /// timeout or on a signal (EINTR).
  std::optional<Datagram> receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
  void sendTo(std::span<const std::uint8_t> bytes, const sockaddr_in& to);
  void sendTo(std::span<const std::uint8_t> bytes, const Endpoint& to);

 private:
  int fd_ = -1;
};

sockaddr_in socketAddress(const Endpoint& e);

}  // namespace seahold::sitl
