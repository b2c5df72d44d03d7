#pragma once
// A transport moves whole frames between the two participants. Implementations: sockets
// (TCP on loopback by default, or a UNIX socket) between two programs, and an in-process
// channel for two participants in one program.
#include <vector>

#include "pcdd/coupling/frame.hpp"

namespace pcdd::coupling {

class Transport {
 public:
  virtual ~Transport() = default;
  // Sends one frame; throws PeerLostError if the peer is gone.
  virtual void send(MessageType type, const std::vector<std::uint8_t>& payload) = 0;
  // Receives one frame into `into` (type set, payload resized to the frame's: its capacity
  // is kept, so a caller that keeps one Frame allocates nothing for frames of a size seen
  // before); throws PeerLostError (closed/died), TimeoutError (no answer within the read
  // time-out) or ProtocolError (malformed header). On a throw `into` is unspecified.
  virtual void receive(Frame& into) = 0;
  // The same into a new Frame.
  Frame receive() {
    Frame f{MessageType::error, {}};
    receive(f);
    return f;
  }
  // Releases the connection; further calls throw.
  virtual void close() = 0;
};

}  // namespace pcdd::coupling
