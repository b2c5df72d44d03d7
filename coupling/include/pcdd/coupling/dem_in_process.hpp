#pragma once
// What a CFD program needs to run a DEM input in its own process (the in-process coupling):
// the run's settings and the one entry point the DEM side's in-process library exports.
// The CFD program loads that library at run time (dlopen) when the user asks for the in-process
// coupling, so it neither includes nor links the DEM code (in-process/ holds the library, for
// LIGGGHTS). Header-only MPI, as mpi_idle_wait.hpp.
#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

#include "pcdd/coupling/cfd_in_process.hpp"

namespace pcdd::coupling {

struct DemRunSettings {
  std::string input;   // the DEM input script
  std::string log;     // the DEM's log file
  std::string screen;  // its screen output: "" = the DEM's default (stdout), "none", or a file
  std::vector<std::pair<std::string, std::string>> variables;  // input variables NAME VALUE
};

// The entry point: runs `settings.input` to its end on a duplicate of `comm`, the DEM's
// coupling calling `cfd` (collective over comm; an error of the DEM ends the process there,
// a failure before the input runs throws). Exported unmangled under kRunDemInProcessSymbol.
using RunDemInProcess = void(MPI_Comm comm, const DemRunSettings& settings, CfdInProcess& cfd);
constexpr const char* kRunDemInProcessSymbol = "pcdd_run_dem_in_process";

}  // namespace pcdd::coupling
