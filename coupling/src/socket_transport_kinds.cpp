#include "pcdd/coupling/socket_transport_kinds.hpp"

#include <utility>

namespace pcdd::coupling {
namespace {

// SocketListener behind the registry's Listener (its accept gives the concrete transport).
class StreamListener final : public Listener {
 public:
  StreamListener(const std::string& endpoint, bool require_run_token)
      : listener_(endpoint, require_run_token) {}
  const std::string& endpoint() const override { return listener_.endpoint(); }
  const std::string& run_token_file() const override { return listener_.run_token_file(); }
  std::unique_ptr<Transport> accept(const TransportOptions& options, AcceptCheck check) override {
    return listener_.accept(options, check);
  }

 private:
  SocketListener listener_;
};

TransportKind stream_kind(std::string scheme, std::string form) {
  TransportKind kind;
  kind.scheme = std::move(scheme);
  kind.form = std::move(form);
  kind.connect = [](const std::string& endpoint, const TransportOptions& options) {
    return std::unique_ptr<Transport>(SocketTransport::connect(endpoint, options));
  };
  kind.listen = [](const std::string& endpoint, bool require_run_token) {
    return std::unique_ptr<Listener>(std::make_unique<StreamListener>(endpoint, require_run_token));
  };
  return kind;
}

}  // namespace

TransportKind tcp_transport_kind() { return stream_kind("tcp", "tcp:HOST:PORT"); }
TransportKind unix_transport_kind() { return stream_kind("unix", "unix:PATH"); }

}  // namespace pcdd::coupling
