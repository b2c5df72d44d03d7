#pragma once
// Runs a LIGGGHTS input inside the gas solver (issue 5, in-process transport): a LIGGGHTS
// instance on a duplicate of the solver's communicator, pcdd's styles registered, the CFD
// object attached for fix coupling/pcdd (transport inprocess), the input file read, the
// instance deleted (its fix coupling/pcdd calls finalize() then). Built only where LIGGGHTS
// and the pcdd plugin are (PCDD_FOAM_HAVE_LIGGGHTS).
#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace pcdd::liggghts {
class CfdInProcess;
}

namespace pcdd {
namespace foam {

struct DemRunSettings {
  std::string input;   // the LIGGGHTS input script
  std::string log;     // -log (LIGGGHTS' log file)
  std::string screen;  // -screen: "" = LIGGGHTS' default (stdout), "none", or a file
  std::vector<std::pair<std::string, std::string>> variables;  // -var NAME VALUE
};

// Returns when the input has been read to its end (a LIGGGHTS ERROR ends the process there).
void run_liggghts_in_process(MPI_Comm comm, const DemRunSettings& settings,
                             liggghts::CfdInProcess& cfd);

}  // namespace foam
}  // namespace pcdd
