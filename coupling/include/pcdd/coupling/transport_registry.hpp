#pragma once
// Transports selected by the endpoint's scheme ("tcp:HOST:PORT", "unix:PATH", ...). Both
// adapters connect and listen through connect_endpoint / listen_endpoint and never look at the
// scheme themselves, so a new transport is its own files plus one line in the list of
// transport_registry.cpp (or a register_transport call before the run, e.g. from a test or a
// plugin): no edit of fix coupling/pcdd, pcddFoam or the peers. (The in-process coupling is not
// an endpoint: `transport inprocess` / `particleSource { type inProcess; }` select it.)
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pcdd/coupling/socket_transport.hpp"
#include "pcdd/coupling/transport.hpp"

namespace pcdd::coupling {

// The options every transport gets (time-outs, the run's token, the payload limit); each
// honours those that apply to it.
using TransportOptions = SocketOptions;

// The waiting side's end of a transport, from binding until the peer arrives.
class Listener {
 public:
  virtual ~Listener() = default;
  // The endpoint the peer connects to, resolved (tcp port 0: the port bound).
  virtual const std::string& endpoint() const = 0;
  // The file that holds the run's token (run_token.hpp); "" if this transport has none.
  virtual const std::string& run_token_file() const = 0;
  // Waits up to options.connect_timeout for the peer; TimeoutError if none comes.
  virtual std::unique_ptr<Transport> accept(const TransportOptions& options,
                                            AcceptCheck check = AcceptCheck::hello) = 0;
};

struct TransportKind {
  std::string scheme;  // the endpoint's text before the first ':', e.g. "tcp"
  std::string form;    // how its endpoints are written, for messages, e.g. "tcp:HOST:PORT"
  std::function<std::unique_ptr<Transport>(const std::string& endpoint,
                                           const TransportOptions& options)>
      connect;
  std::function<std::unique_ptr<Listener>(const std::string& endpoint, bool require_run_token)>
      listen;
};

// Adds a kind; CouplingError if its scheme is empty or already known, or a function is missing.
void register_transport(TransportKind kind);
// Every known kind, the built-in ones first.
std::vector<TransportKind> transport_kinds();
// "tcp:HOST:PORT or unix:PATH": the forms of every kind, for messages.
std::string endpoint_forms();
// The kind whose scheme starts `endpoint`; CouplingError naming the endpoint and the forms
// known if there is none.
TransportKind transport_for(const std::string& endpoint);
// The connecting side: transport_for(endpoint).connect(endpoint, options).
std::unique_ptr<Transport> connect_endpoint(const std::string& endpoint,
                                            const TransportOptions& options);
// The listening side: binds now (the returned listener's endpoint() is where to connect).
std::unique_ptr<Listener> listen_endpoint(const std::string& endpoint, bool require_run_token);

}  // namespace pcdd::coupling
