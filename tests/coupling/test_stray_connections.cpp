// Stray connections to the listening port (issue 13): random bytes, an HTTP request, a
// connect-and-close, a connection that sends nothing, a pcdd header of another message. None
// may end the run: SocketListener::accept drops each with a one-line note and keeps waiting,
// and the real peer, connecting afterwards within the connect time-out, couples normally.
// Both sides run in threads; every wait is bounded by short time-outs.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <chrono>
#include <functional>
#include <mutex>
#include <netinet/in.h>
#include <csignal>
#include <random>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/socket_transport.hpp"
#include "reference_settings.hpp"

using namespace pcdd::coupling;
using Clock = std::chrono::steady_clock;

namespace {

using test_fixtures::cfd_settings;
using test_fixtures::dem_settings;

// A plain socket connected to `endpoint` (tcp:HOST:PORT or unix:PATH), -1 on failure.
int raw_connect(const std::string& endpoint) {
  if (endpoint.rfind("unix:", 0) == 0) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", endpoint.substr(5).c_str());
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      return -1;
    }
    return fd;
  }
  const int port = std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void send_bytes(int fd, const std::string& bytes) {
  ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL),
            static_cast<ssize_t>(bytes.size()));
}

std::string random_bytes(std::size_t n) {
  std::mt19937 g(13);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(g() & 0xff);
  if (s[0] == 'P') s[0] = 'Q';  // not by chance the magic's first byte
  return s;
}

std::string header_bytes(MessageType type, std::uint64_t size) {
  std::uint8_t h[kFrameHeaderSize];
  write_frame_header(type, size, h);
  return std::string(reinterpret_cast<char*>(h), sizeof h);
}

// The notes accept() writes, collected.
struct Notes {
  std::mutex m;
  std::vector<std::string> lines;
  std::string all() {
    std::lock_guard<std::mutex> l(m);
    std::string s;
    for (const auto& x : lines) s += x + "\n";
    return s;
  }
  std::size_t count() {
    std::lock_guard<std::mutex> l(m);
    return lines.size();
  }
};

SocketOptions options(Notes& notes, double connect_timeout = 5.0) {
  SocketOptions o;
  o.connect_timeout = connect_timeout;
  o.read_timeout = 5;
  o.note = [&notes](const std::string& s) {
    std::lock_guard<std::mutex> l(notes.m);
    notes.lines.push_back(s);
  };
  return o;
}

// Waits (bounded) until accept() has written `n` notes: the stray was seen before the real
// peer comes.
void wait_for_notes(Notes& notes, std::size_t n) {
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (notes.count() < n && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// A short coupled run through `listener`: the real DEM peer connects (after `before_peer`
// returns, in its own thread) and both sides do two coupling steps.
void couple(SocketListener& listener, SocketOptions opt,
            const std::function<void()>& before_peer = [] {}) {
  const std::string endpoint = listener.endpoint();
  std::string dem_error;
  std::thread dem_side([&] {
    try {
      before_peer();
      SocketOptions o;
      o.connect_timeout = 5;
      o.read_timeout = 5;
      Participant dem(dem_settings(), SocketTransport::connect(endpoint, o));
      dem.handshake();
      for (int step = 0; step < 2; ++step) {
        ParticleState s;
        s.id = {1, 2};
        s.position = {0, 0, 0, 1e-4, 0, 0};
        s.velocity = {0, 0.1, 0, 0, 0.2, 0};
        s.diameter = {54e-6, 54e-6};
        s.porosity = {0.9, 0.8};
        dem.send(s);
        const FluidAtParticles f = dem.receive_fluid_at_particles();
        ExchangedMomentum m;
        m.id = f.id;
        m.impulse.assign(6, 1e-12 * (step + 1));
        dem.send(m);
      }
      dem.finalize();
    } catch (const std::exception& e) {
      dem_error = e.what();
    }
  });
  try {
    Participant cfd(cfd_settings(), listener.accept(opt));
    EXPECT_EQ(cfd.handshake().dem_time_step, 2.5e-7);
    for (int step = 0; step < 2; ++step) {
      const ParticleState s = cfd.receive_particle_state();
      FluidAtParticles f;
      f.id = s.id;
      f.beta = {1e-7, 2e-7};
      f.gas_velocity.assign(6, 1.0);
      f.pressure_gradient.assign(6, -10.0);
      cfd.send(f);
      const ExchangedMomentum m = cfd.receive_exchanged_momentum();
      EXPECT_EQ(m.impulse.at(0), 1e-12 * (step + 1));
    }
    cfd.finalize();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "the listening side failed: " << e.what();
  }
  dem_side.join();
  EXPECT_EQ(dem_error, "");
}

// One stray that sends `bytes` (and hangs up if `close_after`) while accept() waits; the real
// peer connects once the stray's note is written, i.e. after the listener dropped it.
void stray_then_peer(const std::string& bytes, bool close_after,
                     const std::string& expected_note) {
  SocketListener listener("tcp:127.0.0.1:0");
  Notes notes;
  const auto t0 = Clock::now();
  std::thread accept_side(
      [&] { couple(listener, options(notes), [&] { wait_for_notes(notes, 1); }); });
  const int stray = raw_connect(listener.endpoint());
  EXPECT_GE(stray, 0);
  if (stray >= 0 && !bytes.empty()) send_bytes(stray, bytes);
  if (stray >= 0 && close_after) ::close(stray);
  accept_side.join();
  if (stray >= 0 && !close_after) ::close(stray);
  const std::string all = notes.all();
  EXPECT_NE(all.find(expected_note), std::string::npos) << "notes:\n" << all;
  EXPECT_NE(all.find("still waiting for the peer"), std::string::npos) << all;
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 5.0);
}

}  // namespace

TEST(StrayConnections, RandomBytesAreDroppedAndTheRealPeerCouples) {
  stray_then_peer(random_bytes(64), false, "not a pcdd coupling peer");
}

TEST(StrayConnections, HttpRequestIsDroppedNamingWhatItSent) {
  stray_then_peer("GET / HTTP/1.1\r\nHost: localhost\r\n\r\n", false,
                  "it sent 'GET / HTTP/1.1\\x0d\\x0a");
}

TEST(StrayConnections, ConnectAndCloseIsDropped) {
  stray_then_peer("", true, "closed without sending anything");
}

TEST(StrayConnections, SilentConnectionDoesNotBlockTheRealPeer) {
  SocketListener listener("tcp:127.0.0.1:0");
  Notes notes;
  const int stray = raw_connect(listener.endpoint());  // first, sends nothing, stays open
  ASSERT_GE(stray, 0);
  couple(listener, options(notes),
         [] { std::this_thread::sleep_for(std::chrono::milliseconds(100)); });
  const std::string all = notes.all();
  EXPECT_NE(all.find("closed 1 other connection(s)"), std::string::npos) << all;
  char c;
  EXPECT_EQ(::recv(stray, &c, 1, 0), 0) << "the silent stray was not closed";
  ::close(stray);
}

TEST(StrayConnections, PcddHeaderOfAnotherMessageOrCutShortIsDropped) {
  SocketListener listener("tcp:127.0.0.1:0");
  const std::string ep = listener.endpoint();
  Notes notes;
  std::thread accept_side(
      [&] { couple(listener, options(notes), [&] { wait_for_notes(notes, 3); }); });
  // A pcdd header, but of a particles message: not the start of a handshake.
  int fd = raw_connect(ep);
  send_bytes(fd, header_bytes(MessageType::particles, 8) + std::string(8, '\0'));
  wait_for_notes(notes, 1);
  ::close(fd);
  // The first two bytes of the magic, then hang-up.
  fd = raw_connect(ep);
  send_bytes(fd, "PC");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::close(fd);
  wait_for_notes(notes, 2);
  // Three bytes that are no header at all.
  fd = raw_connect(ep);
  send_bytes(fd, "\x01\x02\x03");
  ::close(fd);
  accept_side.join();
  const std::string all = notes.all();
  EXPECT_NE(all.find("it sent 'PCDD"), std::string::npos) << all;
  EXPECT_NE(all.find("it closed after 2 bytes"), std::string::npos) << all;
  EXPECT_NE(all.find("\\x01\\x02\\x03"), std::string::npos) << all;
}

TEST(StrayConnections, EveryKindOverAUnixSocketThenTheRealPeer) {
  const std::string path = "/tmp/pcdd-stray-" + std::to_string(::getpid()) + ".sock";
  SocketListener listener("unix:" + path);
  const std::string ep = listener.endpoint();
  Notes notes;
  const int silent = raw_connect(ep);
  ASSERT_GE(silent, 0);
  std::thread accept_side(
      [&] { couple(listener, options(notes), [&] { wait_for_notes(notes, 2); }); });
  const int junk = raw_connect(ep);  // stays open: dropped by the listener, not by itself
  send_bytes(junk, random_bytes(100));
  const int fd = raw_connect(ep);
  ::close(fd);
  accept_side.join();
  ::close(junk);
  const std::string all = notes.all();
  EXPECT_NE(all.find("not a pcdd coupling peer (it sent '"), std::string::npos) << all;
  EXPECT_NE(all.find("closed without sending anything"), std::string::npos) << all;
  EXPECT_NE(all.find("closed 1 other connection(s)"), std::string::npos) << all;
  ::close(silent);
}

TEST(StrayConnections, OnlyStraysIsAConnectTimeoutCountingThem) {
  SocketListener listener("tcp:127.0.0.1:0");
  const std::string ep = listener.endpoint();
  Notes notes;
  const int silent = raw_connect(ep);
  int http = raw_connect(ep);
  send_bytes(http, "GET / HTTP/1.1\r\n\r\n");
  const auto t0 = Clock::now();
  try {
    listener.accept(options(notes, 0.5));
    FAIL() << "a stray was accepted";
  } catch (const TimeoutError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("connect time-out"), std::string::npos) << what;
    EXPECT_NE(what.find("1 connection(s) that were not a pcdd peer dropped, 1 that sent no hello"),
              std::string::npos)
        << what;
  }
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 3.0);
  ::close(silent);
  ::close(http);
}

// Strays that fill the backlog of a listener not (yet) in accept(): the kernel drops the real
// peer's SYN, and its connect must end at its own connect time-out (TimeoutError naming the
// endpoint), not block for the kernel's SYN retries (about two minutes). The connecting side
// runs in a child process, so a blocking connect cannot hang the test (killed after 10 s).
TEST(StrayConnections, FullBacklogEndsTheConnectAtItsTimeOut) {
  SocketListener listener("tcp:127.0.0.1:0");
  const std::string ep = listener.endpoint();
  const int port = std::stoi(ep.substr(ep.rfind(':') + 1));
  std::vector<int> strays;
  for (int i = 0; i < 40; ++i) {  // more than the backlog (16, +1 on Linux)
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);  // EINPROGRESS for the dropped
    strays.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    int code = 3;
    try {
      SocketOptions o;
      o.connect_timeout = 0.5;
      SocketTransport::connect(ep, o);
      code = 1;  // connected through a full backlog?
    } catch (const TimeoutError& e) {
      code = std::string(e.what()).find(ep) != std::string::npos ? 0 : 2;
    } catch (...) {
    }
    _exit(code);
  }
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() - t0 > std::chrono::seconds(10)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << "connect blocked beyond its 0.5 s connect time-out";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  for (int fd : strays) ::close(fd);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: connected, 2: time-out not naming the endpoint, 3: other";
  EXPECT_LT(seconds, 3.0);
}
