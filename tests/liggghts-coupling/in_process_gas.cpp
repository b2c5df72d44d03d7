// pcdd_in_process_gas: a program that creates a LIGGGHTS instance itself on MPI_COMM_WORLD (as
// a coupled solver does for the in-process transport), registers pcdd's styles, attaches an
// in-process CFD side for a uniform gas — the physics of uniform_gas_peer, shared through
// liggghts-plugin/peers/uniform_gas.hpp — and runs a LIGGGHTS input whose fix coupling/pcdd
// uses `transport inprocess`. For the tests of the in-process transport (in_process_check.py).
//
//   [mpirun -np N] pcdd_in_process_gas [--dt-cfd DT] [--gas-velocity UX UY UZ]
//       [--pressure-gradient GX GY GZ] [--density RHO] [--viscosity MU] [--drag-law NAME]
//       [--porosity-source cell|kernel] [--cell-porosity EPS] [--report FILE]
//       [--no-attach] [--advance-throws K [--throw-rank R]] -- LIGGGHTS ARGUMENTS (-in FILE ...)
//
// Each rank's CFD side computes the uniform gas for the particles its DEM rank passes (the gas
// is uniform, so no particle needs another rank's cell) and checks that exchanged() brings back
// only particles of its own advance(). At the end rank 0 prints the totals over all ranks (and
// writes them to --report FILE) in uniform_gas_peer's format. --no-attach runs LIGGGHTS without
// a CFD side (bad-input test); --advance-throws K makes advance() throw at coupling step K
// (1 = first), on every rank or only on rank R. abort() prints the reason it was given.
// Exit status: LIGGGHTS' (1 on an ERROR), 0 otherwise; 2 on bad options.
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "input.h"
#include "lammps.h"
#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd_liggghts/in_process.hpp"
#include "pcdd_liggghts/register_styles.hpp"
#include "uniform_gas.hpp"

namespace {

struct Options {
  pcdd::peers::UniformGasOptions gas;
  std::string report_file;
  bool attach = true;
  long throw_at = 0;   // coupling step whose advance() throws; 0 = never
  int throw_rank = -1; // -1 = every rank
  std::vector<char*> liggghts_args;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "pcdd_in_process_gas: ERROR: " << what << "\n";
  std::exit(2);
}

double number(int& i, int argc, char** argv) {
  if (i + 1 >= argc) usage_error(std::string("option ") + argv[i] + " needs a value");
  char* end = nullptr;
  const char* text = argv[++i];
  const double v = std::strtod(text, &end);
  if (*text == '\0' || *end != '\0') usage_error(std::string("not a number: '") + text + "'");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  o.gas.dt_cfd = 0.0;
  o.liggghts_args.push_back(argv[0]);
  int i = 1;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (a == "--dt-cfd") o.gas.dt_cfd = number(i, argc, argv);
    else if (a == "--gas-velocity") for (double& c : o.gas.u) c = number(i, argc, argv);
    else if (a == "--pressure-gradient") for (double& c : o.gas.grad_p) c = number(i, argc, argv);
    else if (a == "--density") o.gas.density = number(i, argc, argv);
    else if (a == "--viscosity") o.gas.viscosity = number(i, argc, argv);
    else if (a == "--drag-law" && i + 1 < argc) o.gas.drag_law = argv[++i];
    else if (a == "--porosity-source" && i + 1 < argc) o.gas.porosity_source = argv[++i];
    else if (a == "--cell-porosity") o.gas.cell_porosity = number(i, argc, argv);
    else if (a == "--report" && i + 1 < argc) o.report_file = argv[++i];
    else if (a == "--no-attach") o.attach = false;
    else if (a == "--advance-throws") o.throw_at = static_cast<long>(number(i, argc, argv));
    else if (a == "--throw-rank") o.throw_rank = static_cast<int>(number(i, argc, argv));
    else usage_error("unknown option or missing value: '" + a + "'");
  }
  if (i == argc) usage_error("no '--' before the LIGGGHTS arguments");
  if (!(o.gas.dt_cfd > 0.0)) usage_error("option --dt-cfd is missing");
  for (++i; i < argc; ++i) o.liggghts_args.push_back(argv[i]);
  return o;
}

// The CFD side of one rank: a uniform gas.
class UniformGasInProcess final : public pcdd::coupling::CfdInProcess {
 public:
  UniformGasInProcess(const Options& o, int rank)
      : gas_(o.gas), throw_at_(o.throw_at), throw_rank_(o.throw_rank), rank_(rank) {}

  pcdd::coupling::CouplingSettings handshake(const pcdd::coupling::CouplingSettings& dem) override {
    // The same rules as a socket peer's handshake; every rank decides alike.
    const auto agreed = pcdd::coupling::agree_settings(gas_.settings(), dem);
    gas_.use_agreed(agreed);
    return agreed;
  }

  void advance(const pcdd::coupling::ParticleState& local,
               pcdd::coupling::FluidAtParticles& out) override {
    ++advances_;
    if (advances_ == throw_at_ && (throw_rank_ < 0 || throw_rank_ == rank_))
      throw pcdd::coupling::CouplingError("uniform gas (in-process test): advance() fails at "
                                          "coupling step " + std::to_string(advances_) +
                                          " on rank " + std::to_string(rank_) +
                                          " (--advance-throws)");
    out = gas_.gas_at(local);
  }

  void exchanged(const pcdd::coupling::ExchangedMomentum& local) override {
    gas_.add_momentum(local);  // ProtocolError for a particle not in this rank's advance()
  }

  void finalize() override { finalized_ = true; }

  void abort(const std::string& why) noexcept override {
    std::fprintf(stderr, "pcdd_in_process_gas: rank %d: abort: %s\n", rank_, why.c_str());
  }

  const pcdd::peers::UniformGas& gas() const { return gas_; }
  bool finalized() const { return finalized_; }

 private:
  pcdd::peers::UniformGas gas_;
  long throw_at_;
  int throw_rank_;
  int rank_;
  long advances_ = 0;
  bool finalized_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Options o = parse(argc, argv);
  std::unique_ptr<UniformGasInProcess> cfd;
  try {
    cfd = std::make_unique<UniformGasInProcess>(o, rank);
  } catch (const std::exception& e) {
    usage_error(std::string("option --drag-law: ") + e.what());
  }

  std::vector<char*> args = o.liggghts_args;
  auto* lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), args.data(), MPI_COMM_WORLD);
  pcdd::liggghts::register_styles(lmp);
  if (o.attach) pcdd::liggghts::attach_in_process_cfd(lmp, cfd.get());
  lmp->input->file();
  // Detached first (the fix keeps its pointer; no later instance at the same address may find
  // this object), then the fix's end of run (last momentum, finalize) happens in the delete.
  pcdd::liggghts::attach_in_process_cfd(lmp, nullptr);
  delete lmp;

  // Totals over the ranks, summed in rank order.
  const auto& mine = cfd->gas().particle_impulse();
  double impulse[3] = {0.0, 0.0, 0.0};
  MPI_Reduce(mine.data(), impulse, 3, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  long particles = cfd->gas().particles_last(), all_particles = 0;
  MPI_Reduce(&particles, &all_particles, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const std::string report = pcdd::peers::uniform_gas_report(
        {impulse[0], impulse[1], impulse[2]}, cfd->gas().steps(), all_particles);
    std::cout << "pcdd_in_process_gas: done (" << (cfd->finalized() ? "finalized" : "NOT finalized")
              << ")\n" << report << std::flush;
    if (!o.report_file.empty()) std::ofstream(o.report_file) << report;
  }
  MPI_Finalize();
  return 0;
}
