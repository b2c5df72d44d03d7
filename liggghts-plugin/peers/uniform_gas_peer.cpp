// uniform_gas_peer: the CFD participant of a pcdd coupling for a gas that is uniform in space
// and time (at rest or in uniform motion, optional uniform pressure gradient), with no mesh.
// For single-particle and dilute studies (settling, relaxation to the gas velocity) and for
// testing the DEM side. It listens; pcdd-liggghts (fix coupling/pcdd) connects.
//
//   uniform_gas_peer --endpoint tcp:127.0.0.1:PORT|unix:PATH --dt-cfd DT --steps N
//       [--gas-velocity UX UY UZ] [--density RHO] [--viscosity MU] [--drag-law NAME]
//       [--drag-coefficient KEY VALUE]... [--porosity-source cell|kernel] [--cell-porosity EPS]
//       [--pressure-gradient GX GY GZ]
//       [--connect-timeout S] [--read-timeout S] [--write-endpoint FILE] [--report FILE]
// --drag-coefficient changes one of the law's coefficients (pcdd_drag_beta --coefficients lists
// them; pcddFoam reads the same from <law>Coeffs); repeat it for several.
//
// Each coupling step: β, u and ∇p at every particle of the uniform gas (uniform_gas.hpp, the
// physics shared with in-process CFD sides); then it receives the drag impulse each particle
// got and accumulates the momentum the gas receives (its negative).
// It prints the totals at the end (and writes them to --report FILE as `key value...` lines).
// Exit status: 0 after an orderly goodbye, 1 on any coupling fault, 2 on bad arguments.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/transport_registry.hpp"
#include "pcdd/errors.hpp"
#include "uniform_gas.hpp"

namespace {

struct Options {
  std::string endpoint;
  long steps = -1;
  pcdd::peers::UniformGasOptions gas;
  pcdd::coupling::SocketOptions socket;
  std::string endpoint_file, report_file;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "uniform_gas_peer: ERROR: " << what << "\n"
            << "usage: uniform_gas_peer --endpoint tcp:HOST:PORT|unix:PATH --dt-cfd DT --steps N\n"
               "  [--gas-velocity UX UY UZ] [--density RHO] [--viscosity MU] [--drag-law NAME]\n"
               "  [--drag-coefficient KEY VALUE]...\n"
               "  [--porosity-source cell|kernel] [--cell-porosity EPS]\n"
               "  [--pressure-gradient GX GY GZ] [--connect-timeout S] [--read-timeout S]\n"
               "  [--write-endpoint FILE] [--report FILE]\n";
  std::exit(2);
}

double number(int& i, int argc, char** argv, const std::string& opt) {
  if (i + 1 >= argc) usage_error("option " + opt + " needs a value");
  char* end = nullptr;
  const char* text = argv[++i];
  const double v = std::strtod(text, &end);
  if (*text == '\0' || *end != '\0' || !std::isfinite(v))
    usage_error("option " + opt + " expects a number, got '" + text + "'");
  return v;
}

double positive(int& i, int argc, char** argv, const std::string& opt) {
  const double v = number(i, argc, argv, opt);
  if (!(v > 0.0)) usage_error("option " + opt + " must be positive, got " + argv[i]);
  return v;
}

std::string word(int& i, int argc, char** argv, const std::string& opt) {
  if (i + 1 >= argc) usage_error("option " + opt + " needs a value");
  return argv[++i];
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--endpoint") o.endpoint = word(i, argc, argv, a);
    else if (a == "--dt-cfd") o.gas.dt_cfd = positive(i, argc, argv, a);
    else if (a == "--steps") {
      const double s = number(i, argc, argv, a);
      if (s < 1 || s != std::floor(s)) usage_error("option --steps must be a positive integer");
      o.steps = static_cast<long>(s);
    } else if (a == "--gas-velocity") {
      for (double& c : o.gas.u) c = number(i, argc, argv, a);
    } else if (a == "--pressure-gradient") {
      for (double& c : o.gas.grad_p) c = number(i, argc, argv, a);
    } else if (a == "--density") o.gas.density = positive(i, argc, argv, a);
    else if (a == "--viscosity") o.gas.viscosity = positive(i, argc, argv, a);
    else if (a == "--drag-law") o.gas.drag_law = word(i, argc, argv, a);
    else if (a == "--drag-coefficient") {  // one of the law's coefficients (checked by the law)
      const std::string key = word(i, argc, argv, a);
      o.gas.drag_coefficients[key] = number(i, argc, argv, a + " " + key);
    }
    else if (a == "--porosity-source") {
      o.gas.porosity_source = word(i, argc, argv, a);
      if (o.gas.porosity_source != "cell" && o.gas.porosity_source != "kernel")
        usage_error("option --porosity-source must be 'cell' or 'kernel', got '" +
                    o.gas.porosity_source + "'");
    } else if (a == "--cell-porosity") {
      o.gas.cell_porosity = number(i, argc, argv, a);
      if (!(o.gas.cell_porosity > 0.0 && o.gas.cell_porosity <= 1.0))
        usage_error("option --cell-porosity must be in (0, 1]");
    } else if (a == "--connect-timeout") o.socket.connect_timeout = positive(i, argc, argv, a);
    else if (a == "--read-timeout") o.socket.read_timeout = positive(i, argc, argv, a);
    else if (a == "--write-endpoint") o.endpoint_file = word(i, argc, argv, a);
    else if (a == "--report") o.report_file = word(i, argc, argv, a);
    else usage_error("unknown option '" + a + "'");
  }
  if (o.endpoint.empty()) usage_error("option --endpoint is missing");
  if (o.gas.dt_cfd <= 0.0) usage_error("option --dt-cfd is missing");
  if (o.steps < 1) usage_error("option --steps is missing");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::unique_ptr<pcdd::peers::UniformGas> gas;
  try {
    gas = std::make_unique<pcdd::peers::UniformGas>(o.gas);
  } catch (const std::exception& e) {
    usage_error(std::string("option --drag-law / --drag-coefficient: ") + e.what());
  }

  std::unique_ptr<pcdd::coupling::Participant> peer;
  long steps_done = 0;
  try {
    // With the run's token (pcdd/coupling/run_token.hpp), written before the endpoint file.
    const auto listening = pcdd::coupling::listen_endpoint(o.endpoint, true);
    pcdd::coupling::Listener& listener = *listening;
    if (!o.endpoint_file.empty()) {
      // Written to a temporary name and renamed, so a reader never sees half a line.
      const std::string tmp = o.endpoint_file + ".tmp";
      std::ofstream(tmp) << listener.endpoint() << "\n";
      std::rename(tmp.c_str(), o.endpoint_file.c_str());
    }
    std::cout << "uniform_gas_peer: listening at " << listener.endpoint() << ", the run's token in "
              << listener.run_token_file() << std::endl;
    peer = std::make_unique<pcdd::coupling::Participant>(gas->settings(), listener.accept(o.socket));
    const auto& agreed = peer->handshake();
    gas->use_agreed(agreed);
    std::cout << "uniform_gas_peer: coupled: DEM step " << agreed.dem_time_step << " s, "
              << peer->dem_steps_per_coupling() << " DEM steps per coupling step" << std::endl;
    // The messages of one step, kept so that every step reuses their storage.
    pcdd::coupling::ParticleState state;
    pcdd::coupling::FluidAtParticles fluid;
    pcdd::coupling::ExchangedMomentum momentum;
    for (long step = 0; step < o.steps; ++step) {
      peer->receive(state);
      gas->gas_at(state, fluid);
      peer->send(fluid);
      peer->receive(momentum);
      gas->add_momentum(momentum);
      ++steps_done;
    }
    peer->finalize();
  } catch (const pcdd::coupling::CouplingError& e) {
    std::string why = e.what();
    if (why.find("got 'goodbye'") != std::string::npos)
      why += " (the DEM side ended the coupled run after " + std::to_string(steps_done) + " of the " +
             std::to_string(o.steps) + " coupling steps given by --steps)";
    if (peer) peer->abort(why);
    std::cerr << "uniform_gas_peer: ERROR: " << why << std::endl;
    return 1;
  } catch (const pcdd::InvalidArgument& e) {
    const std::string why = std::string("drag law input: ") + e.what();
    if (peer) peer->abort(why);
    std::cerr << "uniform_gas_peer: ERROR: " << why << std::endl;
    return 1;
  }

  const std::string report =
      pcdd::peers::uniform_gas_report(gas->particle_impulse(), o.steps, gas->particles_last());
  std::cout << "uniform_gas_peer: done\n" << report << std::flush;
  if (!o.report_file.empty()) std::ofstream(o.report_file) << report;
  return 0;
}
