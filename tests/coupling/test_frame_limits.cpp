// A frame header claiming a huge payload (issue 13): 2^40 bytes, 2^64 - 1, or more than the
// transport's limit (SocketOptions::max_payload_bytes) is refused with a ProtocolError naming
// the length before anything is read or allocated; a length within the limit that the peer
// does not send costs no allocation of the claimed size (checked under an address-space
// limit in a child process). Every wait is bounded by short read time-outs.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/frame.hpp"
#include "pcdd/coupling/socket_transport.hpp"

using namespace pcdd::coupling;
using Clock = std::chrono::steady_clock;

namespace {

// A connected pair of UNIX stream sockets: {the transport's end, the raw peer's end}.
std::pair<int, int> socket_pair() {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) return {-1, -1};
  return {fds[0], fds[1]};
}

void send_header(int fd, MessageType type, std::uint64_t size) {
  std::uint8_t h[kFrameHeaderSize];
  write_frame_header(type, size, h);
  ASSERT_EQ(::send(fd, h, sizeof h, MSG_NOSIGNAL), static_cast<ssize_t>(sizeof h));
}

SocketOptions short_timeouts() {
  SocketOptions o;
  o.connect_timeout = 2;
  o.read_timeout = 2;
  return o;
}

// The ProtocolError text of receiving a frame whose header claims `size` bytes (nothing
// follows the header; the peer stays connected, so only an early refusal is fast).
std::string refusal(std::uint64_t size, const SocketOptions& options, MessageType type,
                    double& seconds) {
  const auto [mine, theirs] = socket_pair();
  EXPECT_GE(mine, 0);
  SocketTransport t(mine, options, "test peer");
  send_header(theirs, type, size);
  const auto t0 = Clock::now();
  std::string what;
  try {
    Frame f{MessageType::error, {}};
    t.receive(f);
    ADD_FAILURE() << "a header claiming " << size << " bytes was accepted";
  } catch (const ProtocolError& e) {
    what = e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ProtocolError: " << e.what();
  }
  seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ::close(theirs);
  return what;
}

}  // namespace

TEST(FrameLimits, HeaderClaimingBeyondTheProtocolLimitIsRefusedAtOnce) {
  for (const std::uint64_t size : {std::uint64_t(1) << 40, kMaxPayloadBytes + 1, ~std::uint64_t(0)}) {
    SCOPED_TRACE(size);
    double seconds = 0;
    const std::string what = refusal(size, short_timeouts(), MessageType::particles, seconds);
    EXPECT_NE(what.find(std::to_string(size)), std::string::npos) << what;
    EXPECT_NE(what.find("payload length"), std::string::npos) << what;
    EXPECT_LT(seconds, 1.0) << "waited for a payload it should have refused";
  }
}

TEST(FrameLimits, HeaderClaimingBeyondTheTransportLimitIsRefusedBeforeReading) {
  SocketOptions o = short_timeouts();
  o.max_payload_bytes = std::uint64_t(1) << 20;
  double seconds = 0;
  const std::string what = refusal((std::uint64_t(1) << 20) + 1, o, MessageType::hello, seconds);
  EXPECT_NE(what.find("1048577"), std::string::npos) << what;
  EXPECT_NE(what.find("limit of 1048576 bytes"), std::string::npos) << what;
  EXPECT_NE(what.find("'hello'"), std::string::npos) << what;
  EXPECT_NE(what.find("test peer"), std::string::npos) << what;
  EXPECT_LT(seconds, 1.0);
  // At the limit a frame still arrives whole.
  const auto [mine, theirs] = socket_pair();
  SocketTransport t(mine, o, "test peer");
  SocketTransport peer(theirs, o, "this side");
  const std::vector<std::uint8_t> payload(std::size_t(1) << 20, 0x5a);
  std::thread sender([&] { peer.send(MessageType::particles, payload); });
  const Frame f = t.receive();
  sender.join();
  EXPECT_TRUE(f.payload == payload);
}

// A header within the protocol's limit whose peer sends 100 bytes of the 3 GiB it claims and
// hangs up: the receiver must end in PeerLostError naming the claimed length, without making
// room for 3 GiB. Run in a child whose address space is limited to what it uses now plus
// 1 GiB: an allocation of the claimed length fails there (std::bad_alloc).
TEST(FrameLimits, LyingLengthWithinTheLimitAllocatesOnlyWhatArrives) {
  const auto [mine, theirs] = socket_pair();
  ASSERT_GE(mine, 0);
  const std::uint64_t claimed = std::uint64_t(3) << 30;
  const pid_t pid = fork();
  if (pid == 0) {
    ::close(theirs);
    int code = 4;
    {
      long pages = 0, rss = 0;
      FILE* statm = std::fopen("/proc/self/statm", "r");
      if (!statm || std::fscanf(statm, "%ld %ld", &pages, &rss) != 2) _exit(5);
      std::fclose(statm);
      const rlim_t limit = static_cast<rlim_t>(pages) * ::sysconf(_SC_PAGESIZE) + (rlim_t(1) << 30);
      const rlimit rl{limit, limit};
      if (::setrlimit(RLIMIT_AS, &rl) != 0) _exit(6);
      try {
        SocketTransport t(mine, short_timeouts(), "lying peer");
        Frame f{MessageType::error, {}};
        t.receive(f);
        code = 1;  // a frame "arrived"
      } catch (const PeerLostError& e) {
        const std::string what = e.what();
        code = what.find("100 of " + std::to_string(claimed) + " bytes") != std::string::npos ? 0 : 2;
        if (code) std::fprintf(stderr, "child: %s\n", e.what());
      } catch (const std::bad_alloc&) {
        code = 3;  // made room for the claimed length
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child: %s\n", e.what());
        code = 4;
      }
    }
    _exit(code);
  }
  ::close(mine);
  send_header(theirs, MessageType::particles, claimed);
  const std::vector<std::uint8_t> some(100, 0x11);
  ASSERT_EQ(::send(theirs, some.data(), some.size(), MSG_NOSIGNAL), 100);
  ::close(theirs);
  // Bounded wait for the child (its read time-out is 2 s).
  int status = 0;
  const auto until = Clock::now() + std::chrono::seconds(20);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > until) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      FAIL() << "the receiving child hung";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "1: accepted, 2: wrong error text, 3: std::bad_alloc (room made for the claimed "
         "length), 4: another error";
}
