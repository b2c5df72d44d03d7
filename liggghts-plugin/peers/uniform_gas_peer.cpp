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
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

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

[[noreturn]] void usage_error(const std::string& what, const std::string& help) {
  std::cerr << "uniform_gas_peer: ERROR: " << what << "\n" << help;
  std::exit(2);
}

// The command line, by CLI11 (as pcdd-riser-stats): a value that is not a number of the
// option's type, out of its range or not finite, an unknown option or a missing value is an
// ERROR naming the option, exit status 2; --help prints the options.
Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{"uniform_gas_peer: the CFD participant of a pcdd coupling for a uniform gas "
               "(no mesh); it listens, pcdd-liggghts connects"};
  // A number that passes `ok`, else the option's error says what it must be.
  const auto number = [](bool (*ok)(double), const std::string& must, const std::string& name) {
    return CLI::Validator(
        [ok, must](std::string& text) {
          double v = 0.0;
          return CLI::detail::lexical_cast(text, v) && ok(v) ? std::string()
                                                             : must + ", got '" + text + "'";
        },
        name);
  };
  const CLI::Validator finite =
      number([](double v) { return std::isfinite(v); }, "expects a finite number", "FINITE");
  const CLI::Validator positive = number([](double v) { return std::isfinite(v) && v > 0.0; },
                                         "expects a positive number", "POSITIVE");
  const CLI::Validator porosity =
      number([](double v) { return v > 0.0 && v <= 1.0; }, "must be in (0, 1]", "(0,1]");
  app.add_option("--endpoint", o.endpoint, "where to listen: " + pcdd::coupling::endpoint_forms())
      ->required();
  app.add_option("--dt-cfd", o.gas.dt_cfd, "the gas step = coupling interval [s]")
      ->required()->check(positive);
  app.add_option("--steps", o.steps, "coupling steps to serve")
      ->required()->check(CLI::Range(1L, std::numeric_limits<long>::max()));
  std::vector<double> u(o.gas.u.begin(), o.gas.u.end()), grad_p(o.gas.grad_p.begin(), o.gas.grad_p.end());
  app.add_option("--gas-velocity", u, "UX UY UZ [m/s]")->expected(3)->check(finite);
  app.add_option("--pressure-gradient", grad_p, "GX GY GZ [Pa/m]")->expected(3)->check(finite);
  app.add_option("--density", o.gas.density, "gas density [kg/m3]")->check(positive)
      ->capture_default_str();
  app.add_option("--viscosity", o.gas.viscosity, "gas dynamic viscosity [Pa s]")
      ->check(positive)->capture_default_str();
  app.add_option("--drag-law", o.gas.drag_law, "a name of pcdd_drag_beta --list")
      ->capture_default_str();
  std::vector<std::pair<std::string, double>> coefficients;
  app.add_option("--drag-coefficient", coefficients,
                 "KEY VALUE: one of the law's coefficients (pcdd_drag_beta --coefficients); "
                 "repeat for several");
  app.add_option("--porosity-source", o.gas.porosity_source, "the porosity fed to the drag law")
      ->check(CLI::IsMember({"cell", "kernel"}))->capture_default_str();
  app.add_option("--cell-porosity", o.gas.cell_porosity, "the gas's uniform porosity")
      ->check(porosity)->capture_default_str();
  app.add_option("--connect-timeout", o.socket.connect_timeout, "wait for the DEM side [s]")
      ->check(positive)->capture_default_str();
  app.add_option("--read-timeout", o.socket.read_timeout, "wait for one message [s]")
      ->check(positive)->capture_default_str();
  app.add_option("--write-endpoint", o.endpoint_file, "write the bound endpoint to FILE");
  app.add_option("--report", o.report_file, "write the totals to FILE");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::exit(app.exit(e));
  } catch (const CLI::ParseError& e) {
    usage_error(e.what(), app.help());
  }
  for (int k = 0; k < 3; ++k) {
    o.gas.u[k] = u[k];
    o.gas.grad_p[k] = grad_p[k];
  }
  for (const auto& kv : coefficients) o.gas.drag_coefficients[kv.first] = kv.second;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::unique_ptr<pcdd::peers::UniformGas> gas;
  try {
    gas = std::make_unique<pcdd::peers::UniformGas>(o.gas);
  } catch (const std::exception& e) {
    usage_error(std::string("option --drag-law / --drag-coefficient: ") + e.what(), "");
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
