// The in-process DEM for LIGGGHTS: the one place where the two codes meet in one program (as
// CFDEMcoupling's twoWayMPI is the one file there that creates a LAMMPS instance). A LIGGGHTS
// instance on a duplicate of the CFD program's communicator, pcdd's styles registered, the CFD
// object attached for fix coupling/pcdd (transport inprocess), the input read to its end, the
// instance deleted (its fix coupling/pcdd calls finalize() then). Built as a shared library
// that pcddFoam loads when particleSource type inProcess asks for it (dem_in_process.hpp).
#include <input.h>
#include <lammps.h>

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "pcdd/coupling/dem_in_process.hpp"
#include "pcdd_liggghts/in_process.hpp"
#include "pcdd_liggghts/register_styles.hpp"

namespace {

void run_liggghts_in_process(MPI_Comm comm, const pcdd::coupling::DemRunSettings& settings,
                             pcdd::coupling::CfdInProcess& cfd) {
  // LIGGGHTS' command line, as the pcdd-liggghts launcher would get it.
  std::vector<std::string> words = {"pcddFoam", "-log", settings.log};
  if (!settings.screen.empty()) {
    words.push_back("-screen");
    words.push_back(settings.screen);
  }
  for (const auto& v : settings.variables) {
    words.push_back("-var");
    words.push_back(v.first);
    words.push_back(v.second);
  }
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);

  // A communicator of its own: LIGGGHTS' messages never mix with the solver's.
  MPI_Comm dem = MPI_COMM_NULL;
  MPI_Comm_dup(comm, &dem);
  {
    std::unique_ptr<LAMMPS_NS::LAMMPS> lmp(
        new LAMMPS_NS::LAMMPS(static_cast<int>(words.size()), argv.data(), dem));
    pcdd::liggghts::register_styles(lmp.get());
    pcdd::liggghts::attach_in_process_cfd(lmp.get(), &cfd);
    lmp->input->file(settings.input.c_str());
    // Deleting the instance destroys its fixes: fix coupling/pcdd calls cfd.finalize().
  }
  MPI_Comm_free(&dem);
}

}  // namespace

// The entry point the CFD program looks up (pcdd::coupling::kRunDemInProcessSymbol).
extern "C" __attribute__((visibility("default"))) void pcdd_run_dem_in_process(
    MPI_Comm comm, const pcdd::coupling::DemRunSettings& settings,
    pcdd::coupling::CfdInProcess& cfd) {
  static_assert(std::is_same_v<decltype(pcdd_run_dem_in_process), pcdd::coupling::RunDemInProcess>,
                "the entry point has the signature the CFD program calls");
  run_liggghts_in_process(comm, settings, cfd);
}
