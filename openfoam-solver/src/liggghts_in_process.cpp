#include "pcdd/foam/liggghts_in_process.hpp"

#include <input.h>
#include <lammps.h>

#include <memory>

#include "pcdd_liggghts/in_process.hpp"
#include "pcdd_liggghts/register_styles.hpp"

namespace pcdd {
namespace foam {

void run_liggghts_in_process(MPI_Comm comm, const DemRunSettings& settings,
                             liggghts::CfdInProcess& cfd) {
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
    liggghts::register_styles(lmp.get());
    liggghts::attach_in_process_cfd(lmp.get(), &cfd);
    lmp->input->file(settings.input.c_str());
    // Deleting the instance destroys its fixes: fix coupling/pcdd calls cfd.finalize().
  }
  MPI_Comm_free(&dem);
}

}  // namespace foam
}  // namespace pcdd
