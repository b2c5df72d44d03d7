#include "pcdd/coupling/transport_registry.hpp"

#include <mutex>
#include <utility>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/socket_transport_kinds.hpp"

namespace pcdd::coupling {
namespace {

// The built-in transports: a new one adds its line here and its header above.
std::vector<TransportKind> builtin_kinds() { return {tcp_transport_kind(), unix_transport_kind()}; }

struct Registry {
  std::mutex mutex;
  std::vector<TransportKind> kinds = builtin_kinds();
};

Registry& registry() {
  static Registry r;
  return r;
}

std::string scheme_of(const std::string& endpoint) {
  const auto colon = endpoint.find(':');
  return colon == std::string::npos ? std::string() : endpoint.substr(0, colon);
}

std::string forms_of(const std::vector<TransportKind>& kinds) {
  std::string text;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    if (k > 0) text += k + 1 == kinds.size() ? " or " : ", ";
    text += kinds[k].form;
  }
  return text;
}

}  // namespace

void register_transport(TransportKind kind) {
  if (kind.scheme.empty() || kind.scheme.find(':') != std::string::npos)
    throw CouplingError("register_transport: scheme '" + kind.scheme +
                        "' must be a non-empty word without ':'");
  if (!kind.connect || !kind.listen)
    throw CouplingError("register_transport: transport '" + kind.scheme +
                        "' needs both a connect and a listen function");
  if (kind.form.empty()) kind.form = kind.scheme + ":...";
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const TransportKind& known : r.kinds)
    if (known.scheme == kind.scheme)
      throw CouplingError("register_transport: a transport for '" + kind.scheme +
                          ":' is already registered");
  r.kinds.push_back(std::move(kind));
}

std::vector<TransportKind> transport_kinds() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.kinds;
}

std::string endpoint_forms() { return forms_of(transport_kinds()); }

TransportKind transport_for(const std::string& endpoint) {
  const std::vector<TransportKind> kinds = transport_kinds();
  const std::string scheme = scheme_of(endpoint);
  for (const TransportKind& kind : kinds)
    if (kind.scheme == scheme) return kind;
  throw CouplingError("endpoint '" + endpoint + "': expected " + forms_of(kinds));
}

std::unique_ptr<Transport> connect_endpoint(const std::string& endpoint,
                                            const TransportOptions& options) {
  return transport_for(endpoint).connect(endpoint, options);
}

std::unique_ptr<Listener> listen_endpoint(const std::string& endpoint, bool require_run_token) {
  return transport_for(endpoint).listen(endpoint, require_run_token);
}

}  // namespace pcdd::coupling
