#include "pcdd/foam/in_process_dem.hpp"

#include <dlfcn.h>

#include <cstdlib>

#include "pcdd/coupling/coupling_error.hpp"

#ifndef PCDD_IN_PROCESS_LIBRARY
#define PCDD_IN_PROCESS_LIBRARY ""
#endif

namespace pcdd::foam {

std::string in_process_dem_library() {
  const char* given = std::getenv("PCDD_IN_PROCESS_LIBRARY");
  return given && *given ? std::string(given) : std::string(PCDD_IN_PROCESS_LIBRARY);
}

InProcessDem::InProcessDem(const std::string& library) : library_(library) {
  if (library_.empty())
    throw coupling::CouplingError(
        "no in-process DEM library: this pcddFoam was built without LIGGGHTS (libliggghts-dev "
        "and the pcdd LIGGGHTS plugin) and PCDD_IN_PROCESS_LIBRARY is not set; use type socket "
        "with pcdd-liggghts, or rebuild with LIGGGHTS");
  // RTLD_LOCAL: the DEM's symbols stay its own; MPI is already loaded (this program links it).
  void* handle = dlopen(library_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw coupling::CouplingError("the in-process DEM library '" + library_ +
                                  "' cannot be loaded: " + (why ? why : "unknown reason"));
  }
  void* entry = dlsym(handle, coupling::kRunDemInProcessSymbol);
  if (!entry) {
    dlclose(handle);
    throw coupling::CouplingError("'" + library_ + "' is not an in-process DEM library: it has no " +
                                  coupling::kRunDemInProcessSymbol + " entry point");
  }
  run_ = reinterpret_cast<coupling::RunDemInProcess*>(entry);
}

void InProcessDem::run(MPI_Comm comm, const coupling::DemRunSettings& settings,
                       coupling::CfdInProcess& cfd) const {
  run_(comm, settings, cfd);
}

}  // namespace pcdd::foam
