#pragma once
// The in-process DEM library (in-process/, pcdd/coupling/dem_in_process.hpp), loaded when
// particleSource type inProcess asks for it: pcddFoam neither includes nor links LIGGGHTS.
#include <mpi.h>

#include <string>

#include "pcdd/coupling/dem_in_process.hpp"

namespace pcdd::foam {

// The library to load: $PCDD_IN_PROCESS_LIBRARY if set, else the one built with this pcddFoam
// ("" if it was built without LIGGGHTS).
std::string in_process_dem_library();

class InProcessDem {
 public:
  // Loads `library` and finds its entry point; CouplingError naming the library (and the
  // loader's reason, or the missing entry point) otherwise. The library stays loaded until the
  // process ends (the DEM may leave handlers behind that a dlclose would invalidate).
  explicit InProcessDem(const std::string& library);
  // Runs the DEM input to its end (pcdd::coupling::RunDemInProcess).
  void run(MPI_Comm comm, const coupling::DemRunSettings& settings,
           coupling::CfdInProcess& cfd) const;
  const std::string& library() const { return library_; }

 private:
  std::string library_;
  coupling::RunDemInProcess* run_ = nullptr;
};

}  // namespace pcdd::foam
