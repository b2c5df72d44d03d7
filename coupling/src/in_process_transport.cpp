#include "pcdd/coupling/in_process_transport.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

#include "pcdd/coupling/coupling_error.hpp"

namespace pcdd::coupling {
namespace {

// Shared state of one connection: a queue per direction and who is still there.
// Payload buffers circulate instead of being allocated per frame: a receiver swaps the queued
// payload into its Frame and hands its previous buffer to `spare`, where the next send takes
// it (so in a steady exchange no frame allocates).
struct Channel {
  std::mutex m;
  std::condition_variable cv;
  std::deque<Frame> queue[2];  // queue[k]: frames waiting for end k
  bool open[2] = {true, true};
  std::vector<std::vector<std::uint8_t>> spare;
};

class InProcessTransport final : public Transport {
 public:
  InProcessTransport(std::shared_ptr<Channel> c, int end, double read_timeout)
      : c_(std::move(c)), end_(end), read_timeout_(read_timeout) {}
  ~InProcessTransport() override { close(); }

  void send(MessageType type, const std::vector<std::uint8_t>& payload) override {
    std::lock_guard<std::mutex> lock(c_->m);
    if (!c_->open[end_]) throw CouplingError("send on a closed coupling transport");
    if (!c_->open[1 - end_]) throw PeerLostError("in-process coupling peer is gone");
    std::vector<std::uint8_t> buffer;
    if (!c_->spare.empty()) {
      buffer.swap(c_->spare.back());
      c_->spare.pop_back();
    }
    buffer.assign(payload.begin(), payload.end());  // within the buffer's capacity: no allocation
    c_->queue[1 - end_].push_back(Frame{type, std::move(buffer)});
    c_->cv.notify_all();
  }

  using Transport::receive;
  void receive(Frame& into) override {
    std::unique_lock<std::mutex> lock(c_->m);
    if (!c_->open[end_]) throw CouplingError("receive on a closed coupling transport");
    auto& q = c_->queue[end_];
    const bool ready = c_->cv.wait_for(
        lock, std::chrono::duration<double>(read_timeout_),
        [&] { return !q.empty() || !c_->open[1 - end_]; });
    if (!q.empty()) {
      Frame& f = q.front();
      into.type = f.type;
      into.payload.swap(f.payload);
      if (f.payload.capacity() > 0) c_->spare.push_back(std::move(f.payload));
      q.pop_front();
      return;
    }
    if (!ready)
      throw TimeoutError("in-process coupling peer sent nothing for " +
                         std::to_string(read_timeout_) + " s (read time-out)");
    throw PeerLostError("in-process coupling peer closed the connection");
  }

  void close() override {
    std::lock_guard<std::mutex> lock(c_->m);
    c_->open[end_] = false;
    c_->cv.notify_all();
  }

 private:
  std::shared_ptr<Channel> c_;
  int end_;
  double read_timeout_;
};

}  // namespace

std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> make_in_process_pair(
    double read_timeout) {
  auto c = std::make_shared<Channel>();
  return {std::make_unique<InProcessTransport>(c, 0, read_timeout),
          std::make_unique<InProcessTransport>(c, 1, read_timeout)};
}

}  // namespace pcdd::coupling
