#pragma once
// The stream sockets as transports of the registry (transport_registry.hpp): "tcp:HOST:PORT"
// and "unix:PATH", both SocketTransport / SocketListener.
#include "pcdd/coupling/transport_registry.hpp"

namespace pcdd::coupling {

TransportKind tcp_transport_kind();
TransportKind unix_transport_kind();

}  // namespace pcdd::coupling
