#include "pcdd/coupling/socket_transport.hpp"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/run_token.hpp"

namespace pcdd::coupling {
namespace {

// Kernel buffers that hold a whole message of the riser (8230 particles: ≈ 0.6 MB) each way:
// a side that sends its data then goes on at once instead of waiting, chunk by chunk, for its
// peer to wake up and read (bench/coupled, session 13). Asked before connect / listen (TCP's
// window scaling is agreed then) and again on every accepted socket (a UNIX socket does not
// inherit the listener's sizes). A fixed size turns Linux's own growth of TCP buffers off, so
// it is asked only where the kernel allows all of it (net.core.wmem_max and rmem_max, read
// once); elsewhere the kernel's tuning stays.
bool kernel_allows(const char* path, int bytes) {
  std::FILE* f = std::fopen(path, "r");
  if (!f) return false;
  long cap = 0;
  const bool read = std::fscanf(f, "%ld", &cap) == 1;
  std::fclose(f);
  return read && cap >= bytes;
}

void ask_large_buffers(int fd) {
  constexpr int kWanted = 4 << 20;
  static const bool allowed = kernel_allows("/proc/sys/net/core/wmem_max", kWanted) &&
                              kernel_allows("/proc/sys/net/core/rmem_max", kWanted);
  if (!allowed) return;
  for (const int option : {SO_SNDBUF, SO_RCVBUF}) {
    int have = 0;
    socklen_t len = sizeof have;
    if (::getsockopt(fd, SOL_SOCKET, option, &have, &len) == 0 && have >= kWanted) continue;
    ::setsockopt(fd, SOL_SOCKET, option, &kWanted, sizeof kWanted);
  }
}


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

// Sends the run's token and reads the listener's answer (an empty token frame: accepted).
void present_token(SocketTransport& t, const std::string& endpoint, const std::string& token,
                   const std::string& source) {
  t.send(MessageType::token, std::vector<std::uint8_t>(token.begin(), token.end()));
  Frame answer{MessageType::error, {}};
  try {
    t.receive(answer);
  } catch (const PeerLostError& e) {
    throw PeerLostError(std::string(e.what()) + " after this side sent the run's token (from " +
                        source + "): the listener at '" + endpoint +
                        "' is not a pcdd coupling listener of protocol version " +
                        std::to_string(kProtocolVersion) + ", or it stopped");
  }
  if (answer.type == MessageType::token && answer.payload.empty()) return;
  if (answer.type == MessageType::error)
    throw CouplingError("the coupling listener at '" + endpoint + "' refused this connection: " +
                        std::string(answer.payload.begin(), answer.payload.end()) +
                        " (the token sent came from " + source + ")");
  throw ProtocolError("the coupling listener at '" + endpoint + "' answered the run's token with "
                      "a '" + to_string(answer.type) + "' message of " +
                      std::to_string(answer.payload.size()) + " bytes");
}

}  // namespace

std::unique_ptr<SocketTransport> SocketTransport::connect(const std::string& endpoint,
                                                          const SocketOptions& options) {
  const Endpoint e = parse_endpoint(endpoint);
  if (!e.unix_socket && e.port == 0)
    throw CouplingError("endpoint '" + endpoint + "': a connecting side needs a port");
  const auto deadline = deadline_after(options.connect_timeout);
  for (;;) {
    // Non-blocking: a listener whose backlog is full (strays, or a peer not yet accepting)
    // drops the SYN, and a blocking connect would wait for the kernel's SYN retries (about
    // two minutes) whatever the connect time-out says.
    const int fd = ::socket(e.unix_socket ? AF_UNIX : AF_INET,
                            SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) throw CouplingError(sys_error("socket"));
    ask_large_buffers(fd);
    int rc;
    if (e.unix_socket) {
      const sockaddr_un a = unix_address(e);
      rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    } else {
      const sockaddr_in a = tcp_address(e, endpoint);
      rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    }
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      int r;
      do r = ::poll(&p, 1, ms_left(deadline));
      while (r < 0 && errno == EINTR);
      if (r == 0) {
        ::close(fd);
        throw TimeoutError("connect to '" + endpoint + "' did not complete within " +
                           std::to_string(options.connect_timeout) +
                           " s (connect time-out): something listens there but accepts nothing");
      }
      int err = 0;
      socklen_t len = sizeof err;
      if (r < 0) err = errno;
      else if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
      errno = err;
      rc = err == 0 ? 0 : -1;
    }
    if (rc == 0) {
      // Blocking again: reads and writes poll for their own time-outs.
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
      if (!e.unix_socket) {
        const int one = 1;  // frames are small and latency-bound: no Nagle delay
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      }
      auto t = std::make_unique<SocketTransport>(fd, options, endpoint);
      // Looked up once connected: the listener writes its token file before it listens.
      std::string source = "SocketOptions::token";
      const std::string token = options.token.empty() ? find_run_token(endpoint, &source)
                                                      : options.token;
      if (!token.empty()) present_token(*t, endpoint, token, source);
      return t;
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
    // Non-blocking: a blocking sendmsg returns only when the whole frame is queued, so a frame
    // larger than the socket buffers, to a peer that stopped reading, would never reach the
    // time-out above. This way each call queues what fits and the loop polls again.
    const ssize_t w = ::sendmsg(fd_, &msg, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (w < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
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

void SocketTransport::read_all(std::uint8_t* data, std::size_t n, bool frame_start,
                               std::size_t before, std::size_t total) {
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
                          std::to_string(before + got) + " of " +
                          std::to_string(total ? total : n) + " bytes)");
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

void SocketTransport::send_parts(MessageType type, const ConstBytes* parts, std::size_t count) {
  if (fd_ < 0) throw CouplingError("send on a closed coupling transport");
  if (count > kMaxParts)
    throw std::logic_error("SocketTransport::send_parts: " + std::to_string(count) +
                           " parts, at most " + std::to_string(kMaxParts));
  std::size_t size = 0;
  for (std::size_t k = 0; k < count; ++k) size += parts[k].size;
  std::uint8_t header[kFrameHeaderSize];
  write_frame_header(type, size, header);
  iovec iov[kMaxParts + 1];
  iov[0].iov_base = header;
  iov[0].iov_len = sizeof header;
  for (std::size_t k = 0; k < count; ++k) {
    iov[k + 1].iov_base = const_cast<void*>(parts[k].data);  // sendmsg only reads them
    iov[k + 1].iov_len = parts[k].size;
  }
  write_all(iov, static_cast<int>(count + 1));
}

void SocketTransport::receive(Frame& into) {
  if (fd_ < 0) throw CouplingError("receive on a closed coupling transport");
  std::uint8_t header[kFrameHeaderSize];
  read_all(header, sizeof header, true);
  const FrameHeader h = decode_frame_header(header);  // refuses > kMaxPayloadBytes
  const std::uint64_t limit = std::min(options_.max_payload_bytes, kMaxPayloadBytes);
  if (h.payload_size > limit)
    throw ProtocolError("frame header from coupling peer '" + peer_ + "': a '" +
                        to_string(h.type) + "' payload of " + std::to_string(h.payload_size) +
                        " bytes exceeds this transport's limit of " + std::to_string(limit) +
                        " bytes (refused before reading it)");
  into.type = h.type;
  const std::size_t n = static_cast<std::size_t>(h.payload_size);
  if (n <= into.payload.capacity()) {
    into.payload.resize(n);  // capacity kept: no allocation for a size seen before
    if (n) read_all(into.payload.data(), n, false);
    return;
  }
  // A size not seen before: grow with what arrives (the capacity there is, or 1 MiB, then
  // doubling), so a header that claims more than its peer sends costs at most twice what
  // came, not the claimed length.
  constexpr std::size_t first_chunk = std::size_t(1) << 20;
  std::size_t got = 0;
  while (got < n) {
    const std::size_t next = std::min(n, std::max({first_chunk, into.payload.capacity(), 2 * got}));
    into.payload.resize(next);
    read_all(into.payload.data() + got, next - got, false, got, n);
    got = next;
  }
}

SocketListener::SocketListener(const std::string& endpoint, bool require_run_token) : fd_(-1) {
  const Endpoint e = parse_endpoint(endpoint);
  fd_ = ::socket(e.unix_socket ? AF_UNIX : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw CouplingError(sys_error("socket"));
  ask_large_buffers(fd_);  // TCP: inherited by the accepted connections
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
  if (rc == 0 && require_run_token) {
    // Between bind and listen: a peer's connect is refused (and retried) until the token file
    // is there, so it always finds the token.
    try {
      token_ = make_run_token();
      token_path_ = run_token_path(endpoint_);
      write_run_token_file(token_path_, endpoint_, token_);
    } catch (...) {
      ::close(fd_);
      fd_ = -1;
      if (!unix_path_.empty()) ::unlink(unix_path_.c_str());
      throw;
    }
  }
  // A backlog of several: a stray connection waiting to be dropped must not keep the real
  // peer's connect from completing.
  if (rc != 0 || ::listen(fd_, 16) != 0) {
    const std::string msg = sys_error("listen at '" + endpoint + "'");
    ::close(fd_);
    fd_ = -1;
    if (!token_path_.empty()) remove_run_token_file(token_path_);
    throw CouplingError(msg);
  }
}

SocketListener::~SocketListener() {
  if (fd_ >= 0) ::close(fd_);
  if (!unix_path_.empty()) ::unlink(unix_path_.c_str());
  if (!token_path_.empty()) remove_run_token_file(token_path_);
}

namespace {

// The first bytes of a connection, for a note: printable ASCII as is, the rest as \xNN.
std::string shown_bytes(const std::uint8_t* b, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (b[i] >= 0x20 && b[i] < 0x7f && b[i] != '\\') {
      s += static_cast<char>(b[i]);
    } else {
      char x[8];
      std::snprintf(x, sizeof x, "\\x%02x", b[i]);
      s += x;
    }
  }
  return s;
}

// What the first `n` bytes of a connection say about it, for a listener that requires the
// run's token `token` (empty: none required).
enum class FirstBytes {
  hello,      // a hello frame header (no token required)
  token,      // a whole token frame, accepted (the right token, or none required)
  refuse,     // a pcdd peer to refuse with an answer (`why`)
  other,      // not a pcdd peer: drop
  undecided,  // not enough bytes yet
};
struct Verdict {
  FirstBytes kind;
  std::string why;
};

// Largest hello read in full to refuse it (for a clean close: its bytes are read first).
constexpr std::uint64_t kLargestHelloRefused = 1 << 16;

Verdict classify(const std::uint8_t* b, std::size_t n, const std::string& token) {
  std::uint8_t magic[4];
  const std::uint32_t m = kFrameMagic;
  std::memcpy(magic, &m, 4);
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 4); ++i)
    if (b[i] != magic[i]) return {FirstBytes::other, ""};
  if (n < kFrameHeaderSize) return {FirstBytes::undecided, ""};
  std::uint16_t version, type;
  std::uint64_t length;
  std::memcpy(&version, b + 4, 2);
  std::memcpy(&type, b + 6, 2);
  std::memcpy(&length, b + 8, 8);
  const std::string versions =
      version == kProtocolVersion
          ? std::string()
          : " (it speaks protocol version " + std::to_string(version) + ", this listener " +
                std::to_string(kProtocolVersion) + ")";
  if (type == static_cast<std::uint16_t>(MessageType::token)) {
    if (length != kRunTokenLength)
      return {FirstBytes::refuse, "its token frame holds " + std::to_string(length) +
                                      " bytes, a run token " + std::to_string(kRunTokenLength)};
    if (n < kFrameHeaderSize + kRunTokenLength) return {FirstBytes::undecided, ""};
    if (version != kProtocolVersion) return {FirstBytes::refuse, "protocol mismatch" + versions};
    if (token.empty()) return {FirstBytes::token, ""};
    const std::string sent(reinterpret_cast<const char*>(b) + kFrameHeaderSize, kRunTokenLength);
    if (same_run_token(sent, token)) return {FirstBytes::token, ""};
    return {FirstBytes::refuse, "wrong run token"};
  }
  if (type == static_cast<std::uint16_t>(MessageType::hello)) {
    // The version (bytes 4-5) is left to the handshake, whose error names both versions.
    if (token.empty()) return {FirstBytes::hello, ""};
    const std::string why = "no run token sent (a hello came first)" + versions;
    if (length > kLargestHelloRefused) return {FirstBytes::refuse, why};
    if (n < kFrameHeaderSize + length) return {FirstBytes::undecided, ""};
    return {FirstBytes::refuse, why};
  }
  return {FirstBytes::other, ""};
}

// Reads and discards what a connection has sent so far (without waiting), so that closing
// it ends in an orderly FIN after the answer rather than a reset that may destroy it.
void drain(int fd) {
  std::uint8_t sink[4096];
  for (int i = 0; i < 256; ++i) {
    const ssize_t k = ::recv(fd, sink, sizeof sink, MSG_DONTWAIT);
    if (k <= 0 && !(k < 0 && errno == EINTR)) return;
  }
}

// One whole frame, best effort and without waiting (the answer to a connection's first frame
// is small and the socket's buffer empty).
bool send_frame_now(int fd, MessageType type, const std::string& payload) {
  std::vector<std::uint8_t> bytes(kFrameHeaderSize + payload.size());
  write_frame_header(type, payload.size(), bytes.data());
  std::memcpy(bytes.data() + kFrameHeaderSize, payload.data(), payload.size());
  const ssize_t w = ::send(fd, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  return w == static_cast<ssize_t>(bytes.size());
}

}  // namespace

std::unique_ptr<SocketTransport> SocketListener::accept(const SocketOptions& options,
                                                        AcceptCheck check) {
  const auto deadline = deadline_after(options.connect_timeout);
  auto note = [&](const std::string& text) {
    if (options.note) options.note(text);
    else std::cerr << "pcdd coupling: " << text << std::endl;
  };
  // Connections accepted but not yet decided (nothing, or only part of a frame, sent yet).
  std::vector<int> pending;
  std::vector<bool> partial;  // sent the start of a frame: poll for hang-up only
  int dropped = 0, refused = 0;
  struct ClosePending {
    std::vector<int>& fds;
    ~ClosePending() {
      for (int fd : fds) ::close(fd);
    }
  } close_pending{pending};
  auto forget = [&](std::size_t i) {
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i));
    partial.erase(partial.begin() + static_cast<std::ptrdiff_t>(i));
  };
  auto drop = [&](std::size_t i, const std::string& why) {
    ::close(pending[i]);
    forget(i);
    ++dropped;
    note("dropped a connection to '" + endpoint_ + "' that is not a pcdd coupling peer (" + why +
         "); still waiting for the peer");
  };
  // A pcdd peer without the run's token: told why (its connect or handshake reports it),
  // then closed; the listener keeps waiting for the real peer.
  auto refuse = [&](std::size_t i, const std::string& why) {
    const int fd = pending[i];
    forget(i);
    ++refused;
    drain(fd);
    const std::string where =
        token_path_.empty() ? std::string()
                            : "; the listener wrote it with its endpoint to '" + token_path_ +
                                  "' (readable by its user only), where a connecting side of "
                                  "the same user and home directory finds it from the endpoint; "
                                  "elsewhere set the environment variable " + kRunTokenVariable +
                                  " to the token in that file";
    send_frame_now(fd, MessageType::error,
                   why + ": only a peer that sends this run's token is accepted" + where +
                       " (the listener keeps waiting for its peer)");
    ::close(fd);
    note("refused a connection to '" + endpoint_ + "': " + why + "; still waiting for the peer");
  };
  auto hand_over = [&](int fd) {
    ask_large_buffers(fd);  // a UNIX socket does not inherit the listener's
    if (unix_path_.empty()) {
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
    return std::make_unique<SocketTransport>(fd, options, endpoint_);
  };
  auto others_closed = [&] {
    if (!pending.empty())
      note("closed " + std::to_string(pending.size()) + " other connection(s) to '" + endpoint_ +
           "' that sent no hello: the coupling peer came");
  };
  constexpr std::size_t max_pending = 64;  // silent connections held at once
  std::vector<std::uint8_t> head(kFrameHeaderSize + kLargestHelloRefused);
  std::vector<pollfd> p;
  for (;;) {
    p.assign(1, pollfd{fd_, POLLIN, 0});
    bool any_partial = false;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      // POLLRDHUP: a hang-up after part of a frame (whose bytes keep POLLIN set) is seen too.
      p.push_back(pollfd{pending[i], static_cast<short>(partial[i] ? POLLRDHUP : POLLIN | POLLRDHUP), 0});
      any_partial = any_partial || partial[i];
    }
    // The rest of a partly sent frame makes no new POLLIN (the bytes are only peeked at):
    // look again every 10 ms.
    const int left = ms_left(deadline);
    const int r = ::poll(p.data(), p.size(), any_partial ? std::min(left, 10) : left);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw CouplingError(sys_error("poll"));
    auto timed_out = [&] {
      std::string strays;
      if (dropped || refused || !pending.empty())
        strays = " (" + std::to_string(dropped) + " connection(s) that were not a pcdd peer " +
                 "dropped, " + std::to_string(pending.size()) + " that sent no hello closed" +
                 (refused ? ", " + std::to_string(refused) + " without this run's token refused"
                          : std::string()) + ")";
      return TimeoutError("no coupling peer connected to '" + endpoint_ + "' within " +
                          std::to_string(options.connect_timeout) + " s (connect time-out)" +
                          strays);
    };
    if (r == 0 && ms_left(deadline) == 0) throw timed_out();
    // Decide the pending connections first (from the last, so erasing keeps the indices).
    for (std::size_t i = pending.size(); i-- > 0;) {
      const short ev = p[i + 1].revents;
      const bool hung_up = ev & (POLLRDHUP | POLLHUP | POLLERR);
      if (!partial[i] && !(ev & POLLIN) && !hung_up) continue;
      const ssize_t k = ::recv(pending[i], head.data(), head.size(), MSG_PEEK | MSG_DONTWAIT);
      if (k < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
      if (k < 0) {
        drop(i, sys_error("it failed before sending a hello"));
        continue;
      }
      if (k == 0) {
        drop(i, "it closed without sending anything");
        continue;
      }
      const std::size_t got = static_cast<std::size_t>(k);
      const Verdict v = classify(head.data(), got, token_);
      switch (v.kind) {
        case FirstBytes::other:
          drop(i, "it sent '" + shown_bytes(head.data(), std::min<std::size_t>(got, 16)) + "'" +
                      (got >= 4 ? "" : "..."));
          break;
        case FirstBytes::undecided:
          if (hung_up) drop(i, "it closed after " + std::to_string(got) + " bytes");
          else partial[i] = true;
          break;
        case FirstBytes::refuse:
          refuse(i, v.why);
          break;
        case FirstBytes::token: {
          const int fd = pending[i];
          // Take the token frame off the stream (it is all there: peeked) and say yes.
          std::uint8_t frame[kFrameHeaderSize + kRunTokenLength];
          const ssize_t taken = ::recv(fd, frame, sizeof frame, MSG_DONTWAIT);
          if (taken != static_cast<ssize_t>(sizeof frame) ||
              !send_frame_now(fd, MessageType::token, "")) {
            drop(i, "it went while its token was answered");
            break;
          }
          forget(i);
          others_closed();
          return hand_over(fd);  // close_pending closes the others
        }
        case FirstBytes::hello: {
          const int fd = pending[i];
          forget(i);
          others_closed();
          return hand_over(fd);  // close_pending closes the others
        }
      }
    }
    if (ms_left(deadline) == 0) throw timed_out();  // strays keep coming: still a time-out
    if (!(p[0].revents & POLLIN)) continue;
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0 && (errno == EINTR || errno == EAGAIN || errno == ECONNABORTED)) continue;
    if (fd < 0) throw CouplingError(sys_error("accept"));
    if (check == AcceptCheck::none) return hand_over(fd);
    if (pending.size() >= max_pending) {
      // A flood of silent connections: the oldest goes, so the port stays open.
      drop(0, "it sent nothing while " + std::to_string(max_pending) + " more were waiting");
    }
    pending.push_back(fd);
    partial.push_back(false);
  }
}

}  // namespace pcdd::coupling
