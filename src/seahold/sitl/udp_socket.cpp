#include "seahold/sitl/udp_socket.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "seahold/io/atomic_file.hpp"

namespace seahold::sitl {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw io::IoError("UDP: " + what + ": " + std::strerror(errno));
}

}  // namespace

std::optional<Endpoint> parseEndpoint(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size() || text.size() - colon > 6) return std::nullopt;
  const std::string host = text.substr(0, colon), port = text.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const long p = std::stol(port);
  in_addr a{};
  if (p < 1 || p > 65535 || ::inet_pton(AF_INET, host.c_str(), &a) != 1) return std::nullopt;
  return Endpoint{host, static_cast<std::uint16_t>(p)};
}

sockaddr_in socketAddress(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  if (::inet_pton(AF_INET, e.host.c_str(), &a.sin_addr) != 1) throw io::IoError("UDP: not a numeric IPv4 address: " + e.host);
  return a;
}

UdpSocket::UdpSocket(const Endpoint& bind_to) {
  const sockaddr_in a = socketAddress(bind_to);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket");
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    errno = err;
    fail("cannot bind " + bind_to.text());
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

std::uint16_t UdpSocket::port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) fail("getsockname");
  return ntohs(a.sin_port);
}

std::optional<Datagram> UdpSocket::receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (r < 0 && errno == EINTR) return std::nullopt;
  if (r < 0) fail("poll");
  if (r == 0) return std::nullopt;
  Datagram d;
  socklen_t len = sizeof d.from;
  // MSG_TRUNC (Linux): the return value is the datagram's real length, so an oversized one is seen.
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC | MSG_DONTWAIT,
                               reinterpret_cast<sockaddr*>(&d.from), &len);
  if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) return std::nullopt;
  if (n < 0) fail("recvfrom");
  d.size = static_cast<std::size_t>(n);
  return d;
}

void UdpSocket::sendTo(std::span<const std::uint8_t> bytes, const sockaddr_in& to) {
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  // A peer that is not (yet) listening is not an error for a datagram stream: ECONNREFUSED from
  // an earlier ICMP is ignored, as is a full socket buffer (the datagram is dropped, as UDP may).
  if (n < 0 && errno != ECONNREFUSED && errno != EAGAIN && errno != ENOBUFS) fail("sendto");
}

void UdpSocket::sendTo(std::span<const std::uint8_t> bytes, const Endpoint& to) { sendTo(bytes, socketAddress(to)); }

}  // namespace seahold::sitl
