#include "pcdd/coupling/coupling_scheme.hpp"

#include "pcdd/coupling/coupling_error.hpp"

namespace pcdd::coupling {

const char* to_string(CouplingScheme s) {
  return s == CouplingScheme::concurrent ? "concurrent" : "sequential";
}

CouplingScheme parse_coupling_scheme(const std::string& name) {
  if (name == "sequential") return CouplingScheme::sequential;
  if (name == "concurrent") return CouplingScheme::concurrent;
  throw CouplingError("coupling scheme '" + name + "' is not one of: sequential concurrent");
}

}  // namespace pcdd::coupling
