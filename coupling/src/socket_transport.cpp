#include "pcdd/coupling/socket_transport.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>

#include "pcdd/coupling/coupling_error.hpp"

namespace pcdd::coupling {
namespace {

using Clock = std::chrono::steady_clock;

struct Endpoint {
  bool unix_socket = false;
  std::string host = "127.0.0.1";
  int port = 0;
  std::string path;
};

Endpoint parse_endpoint(const std::string& text) {
  Endpoint e;
  if (text.rfind("unix:", 0) == 0) {
    e.unix_socket = true;
    e.path = text.substr(5);
    if (e.path.empty() || e.path.size() >= sizeof(sockaddr_un::sun_path))
      throw CouplingError("endpoint '" + text + "': UNIX socket path empty or too long");
    return e;
  }
  if (text.rfind("tcp:", 0) != 0)
    throw CouplingError("endpoint '" + text + "': expected tcp:HOST:PORT or unix:PATH");
  const std::string rest = text.substr(4);
  const auto colon = rest.rfind(':');
  const std::string port = colon == std::string::npos ? rest : rest.substr(colon + 1);
  if (colon != std::string::npos && colon > 0) e.host = rest.substr(0, colon);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 0 || p > 65535)
    throw CouplingError("endpoint '" + text + "': port must be an integer in [0, 65535]");
  e.port = static_cast<int>(p);
  return e;
}

sockaddr_in tcp_address(const Endpoint& e, const std::string& text) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(e.port));
  if (inet_pton(AF_INET, e.host.c_str(), &a.sin_addr) != 1)
    throw CouplingError("endpoint '" + text + "': host must be a numeric IPv4 address");
  return a;
}

sockaddr_un unix_address(const Endpoint& e) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, e.path.c_str(), sizeof(a.sun_path) - 1);
  return a;
}

std::string sys_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// Milliseconds left before the deadline, at least 0.
int ms_left(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() + std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

}  // namespace

std::unique_ptr<SocketTransport> SocketTransport::connect(const std::string& endpoint,
                                                          const SocketOptions& options) {
  const Endpoint e = parse_endpoint(endpoint);
  if (!e.unix_socket && e.port == 0)
    throw CouplingError("endpoint '" + endpoint + "': a connecting side needs a port");
  const auto deadline = deadline_after(options.connect_timeout);
  for (;;) {
    const int fd = ::socket(e.unix_socket ? AF_UNIX : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw CouplingError(sys_error("socket"));
    int rc;
    if (e.unix_socket) {
      const sockaddr_un a = unix_address(e);
      rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    } else {
      const sockaddr_in a = tcp_address(e, endpoint);
      rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    }
    if (rc == 0) {
      if (!e.unix_socket) {
        const int one = 1;  // frames are small and latency-bound: no Nagle delay
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      }
      return std::make_unique<SocketTransport>(fd, options, endpoint);
    }
    const int err = errno;
    ::close(fd);
    // The listener may not be up yet: retry until the connect time-out.
    if (err != ECONNREFUSED && err != ENOENT && err != EAGAIN && err != EINTR) {
      errno = err;
      throw CouplingError(sys_error("connect to '" + endpoint + "'"));
    }
    if (ms_left(deadline) == 0)
      throw TimeoutError("no coupling peer listening at '" + endpoint + "' within " +
                         std::to_string(options.connect_timeout) + " s (connect time-out)");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

SocketTransport::SocketTransport(int fd, const SocketOptions& options, std::string peer)
    : fd_(fd), options_(options), peer_(std::move(peer)) {}

SocketTransport::~SocketTransport() { close(); }

void SocketTransport::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void SocketTransport::write_all(struct iovec* iov, int count) {
  const auto deadline = deadline_after(options_.read_timeout);
  // Skip empty buffers up front, so that `count == 0` means everything was written.
  while (count > 0 && iov->iov_len == 0) ++iov, --count;
  while (count > 0) {
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, ms_left(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw CouplingError(sys_error("poll"));
    if (r == 0)
      throw TimeoutError("coupling peer '" + peer_ + "' took no data for " +
                         std::to_string(options_.read_timeout) + " s (read time-out)");
    msghdr msg{};
    msg.msg_iov = iov;
    msg.msg_iovlen = static_cast<decltype(msg.msg_iovlen)>(count);
    const ssize_t w = ::sendmsg(fd_, &msg, MSG_NOSIGNAL);
    if (w < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (w < 0) throw PeerLostError(sys_error("coupling peer '" + peer_ + "' lost while sending"));
    // A partial write: drop what went out and resume in the middle of a buffer.
    std::size_t done = static_cast<std::size_t>(w);
    while (count > 0 && done >= iov->iov_len) {
      done -= iov->iov_len;
      ++iov, --count;
    }
    if (count > 0) {
      iov->iov_base = static_cast<std::uint8_t*>(iov->iov_base) + done;
      iov->iov_len -= done;
    }
  }
}

void SocketTransport::read_all(std::uint8_t* data, std::size_t n, bool frame_start) {
  const auto deadline = deadline_after(options_.read_timeout);
  std::size_t got = 0;
  while (got < n) {
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, ms_left(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw CouplingError(sys_error("poll"));
    if (r == 0)
      throw TimeoutError("coupling peer '" + peer_ + "' sent nothing for " +
                         std::to_string(options_.read_timeout) + " s (read time-out)");
    const ssize_t k = ::recv(fd_, data + got, n - got, 0);
    if (k < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (k < 0) throw PeerLostError(sys_error("coupling peer '" + peer_ + "' lost while receiving"));
    if (k == 0) {
      if (frame_start && got == 0)
        throw PeerLostError("coupling peer '" + peer_ + "' closed the connection");
      throw PeerLostError("coupling peer '" + peer_ + "' closed the connection mid-message (" +
                          std::to_string(got) + " of " + std::to_string(n) + " bytes)");
    }
    got += static_cast<std::size_t>(k);
  }
}

void SocketTransport::send(MessageType type, const std::vector<std::uint8_t>& payload) {
  if (fd_ < 0) throw CouplingError("send on a closed coupling transport");
  std::uint8_t header[kFrameHeaderSize];
  write_frame_header(type, payload.size(), header);
  iovec iov[2];
  iov[0].iov_base = header;
  iov[0].iov_len = sizeof header;
  iov[1].iov_base = const_cast<std::uint8_t*>(payload.data());  // sendmsg only reads it
  iov[1].iov_len = payload.size();
  write_all(iov, 2);
}

void SocketTransport::receive(Frame& into) {
  if (fd_ < 0) throw CouplingError("receive on a closed coupling transport");
  std::uint8_t header[kFrameHeaderSize];
  read_all(header, sizeof header, true);
  const FrameHeader h = decode_frame_header(header);
  into.type = h.type;
  into.payload.resize(h.payload_size);  // capacity kept: no allocation for a size seen before
  if (h.payload_size) read_all(into.payload.data(), into.payload.size(), false);
}

SocketListener::SocketListener(const std::string& endpoint) : fd_(-1) {
  const Endpoint e = parse_endpoint(endpoint);
  fd_ = ::socket(e.unix_socket ? AF_UNIX : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw CouplingError(sys_error("socket"));
  int rc;
  if (e.unix_socket) {
    ::unlink(e.path.c_str());  // a stale socket file of an earlier run
    const sockaddr_un a = unix_address(e);
    rc = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    unix_path_ = e.path;
    endpoint_ = endpoint;
  } else {
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a = tcp_address(e, endpoint);
    rc = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    if (rc == 0) {
      socklen_t len = sizeof a;
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
      endpoint_ = "tcp:" + e.host + ":" + std::to_string(ntohs(a.sin_port));
    }
  }
  if (rc != 0 || ::listen(fd_, 1) != 0) {
    const std::string msg = sys_error("listen at '" + endpoint + "'");
    ::close(fd_);
    fd_ = -1;
    throw CouplingError(msg);
  }
}

SocketListener::~SocketListener() {
  if (fd_ >= 0) ::close(fd_);
  if (!unix_path_.empty()) ::unlink(unix_path_.c_str());
}

std::unique_ptr<SocketTransport> SocketListener::accept(const SocketOptions& options) {
  const auto deadline = deadline_after(options.connect_timeout);
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, ms_left(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw CouplingError(sys_error("poll"));
    if (r == 0)
      throw TimeoutError("no coupling peer connected to '" + endpoint_ + "' within " +
                         std::to_string(options.connect_timeout) + " s (connect time-out)");
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0 && (errno == EINTR || errno == EAGAIN || errno == ECONNABORTED)) continue;
    if (fd < 0) throw CouplingError(sys_error("accept"));
    if (unix_path_.empty()) {
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
    return std::make_unique<SocketTransport>(fd, options, endpoint_);
  }
}

}  // namespace pcdd::coupling
