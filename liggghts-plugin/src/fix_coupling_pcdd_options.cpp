#include "fix_coupling_pcdd_options.hpp"

#include <vector>

#include "keyword_parsing.hpp"
#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/transport_registry.hpp"

namespace pcdd::liggghts {
namespace {

// Whether a transport of the registry takes this endpoint's scheme (the endpoint itself is
// checked when it is used: host, port, path).
bool known_transport(const std::string& endpoint) {
  try {
    coupling::transport_for(endpoint);
    return true;
  } catch (const coupling::CouplingError&) {
    return false;
  }
}

}  // namespace

CouplingPcddOptions read_coupling_pcdd_options(LAMMPS_NS::Error* error, int narg, char** arg) {
  constexpr const char* kStyle = "fix coupling/pcdd";
  CouplingPcddOptions o;
  KeywordReader kw(error, kStyle, narg, arg, 3);
  bool have_transport = false;
  std::vector<std::string> socket_keywords;  // given, for the check against transport inprocess
  while (!kw.done()) {
    const std::string key = kw.keyword();
    if (key == "transport") {
      const std::string kind = kw.word("transport");
      if (kind == "socket") o.transport = CouplingPcddOptions::Transport::socket;
      else if (kind == "inprocess") o.transport = CouplingPcddOptions::Transport::inprocess;
      else kw.fail("keyword 'transport' must be 'socket' or 'inprocess', got '" + kind + "'");
      have_transport = true;
    } else if (key == "endpoint") {
      o.endpoint = kw.word("endpoint");
      if (!known_transport(o.endpoint))
        kw.fail("keyword 'endpoint' expects " + coupling::endpoint_forms() + ", got '" +
                o.endpoint + "'");
      socket_keywords.push_back(key);
    } else if (key == "connect_timeout") {
      o.socket.connect_timeout = kw.positive("connect_timeout");
      socket_keywords.push_back(key);
    } else if (key == "read_timeout") {
      o.socket.read_timeout = kw.positive("read_timeout");
      socket_keywords.push_back(key);
    } else if (key == "porosity") {
      o.porosity_fix_id = kw.word("porosity");
      if (o.porosity_fix_id.rfind("f_", 0) == 0) o.porosity_fix_id = o.porosity_fix_id.substr(2);
    } else if (key == "drag_law") {
      o.drag_law = kw.word("drag_law");
    } else if (key == "porosity_source") {
      o.porosity_source = kw.word("porosity_source");
      if (o.porosity_source != "cell" && o.porosity_source != "kernel")
        kw.fail("keyword 'porosity_source' must be 'cell' or 'kernel', got '" +
                o.porosity_source + "'");
    } else if (key == "coupling_scheme") {
      o.coupling_scheme = kw.word("coupling_scheme");
      if (o.coupling_scheme != "sequential" && o.coupling_scheme != "concurrent")
        kw.fail("keyword 'coupling_scheme' must be 'sequential' or 'concurrent', got '" +
                o.coupling_scheme + "'");
    } else if (key == "check") {
      const std::string mode = kw.word("check");
      if (mode == "warn") o.check = CouplingPcddOptions::CheckMode::warn;
      else if (mode == "error") o.check = CouplingPcddOptions::CheckMode::error;
      else if (mode == "off") o.check = CouplingPcddOptions::CheckMode::off;
      else kw.fail("keyword 'check' must be 'warn', 'error' or 'off', got '" + mode + "'");
    } else if (key == "impact_velocity") {
      o.impact_velocity = kw.positive("impact_velocity");
    } else if (key == "progress") {
      const std::string text = kw.word("progress");
      long steps = 0;
      if (text == "off") o.progress_every = 0;
      else if (to_long(text.c_str(), steps) && steps >= 1) o.progress_every = steps;
      else kw.fail("keyword 'progress' expects a positive integer (coupling steps) or 'off', got '" +
                   text + "'");
    } else if (key == "progress_wall") {
      const std::string text = kw.word("progress_wall");
      double seconds = 0.0;
      if (text == "off") o.progress_wall = 0.0;
      else if (to_double(text.c_str(), seconds) && seconds > 0.0) o.progress_wall = seconds;
      else kw.fail("keyword 'progress_wall' expects a positive number (seconds) or 'off', got '" +
                   text + "'");
    } else {
      kw.fail("unknown keyword '" + key +
              "' (expected transport, endpoint, connect_timeout, read_timeout, porosity, "
              "drag_law, porosity_source, coupling_scheme, check, impact_velocity, progress, "
              "progress_wall)");
    }
  }
  if (!have_transport)
    kw.fail("keyword 'transport' is missing (transport socket or transport inprocess)");
  if (o.transport == CouplingPcddOptions::Transport::socket) {
    if (o.endpoint.empty())
      kw.fail("keyword 'endpoint' is missing (endpoint " + coupling::endpoint_forms() + ")");
  } else if (!socket_keywords.empty()) {
    kw.fail("keyword '" + socket_keywords.front() +
            "' applies to transport socket only (with transport inprocess the CFD side is in "
            "this program: there is no endpoint and no time-out)");
  }
  if (o.porosity_source == "kernel" && o.porosity_fix_id.empty())
    kw.fail("porosity_source kernel needs keyword 'porosity' (the ID of a fix porosity/kernel)");
  return o;
}

}  // namespace pcdd::liggghts
