// The registry of in-process CFD sides (pcdd_liggghts/in_process.hpp): one map for the whole
// program, keyed by the LIGGGHTS instance, in this shared library so that the solver that
// attaches and the fix that looks up see the same one.
#include "pcdd_liggghts/in_process.hpp"

#include <map>
#include <mutex>

namespace pcdd::liggghts {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<const LAMMPS_NS::LAMMPS*, coupling::CfdInProcess*> cfd;
};

Registry& registry() {
  static Registry r;  // constructed on first use: safe from any static initialiser
  return r;
}

}  // namespace

void attach_in_process_cfd(LAMMPS_NS::LAMMPS* lmp, coupling::CfdInProcess* cfd) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (cfd) r.cfd[lmp] = cfd;
  else r.cfd.erase(lmp);  // attaching nullptr detaches
}

coupling::CfdInProcess* in_process_cfd(LAMMPS_NS::LAMMPS* lmp) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.cfd.find(lmp);
  return it == r.cfd.end() ? nullptr : it->second;
}

}  // namespace pcdd::liggghts
