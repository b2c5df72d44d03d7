#pragma once
// The keywords of fix coupling/pcdd (liggghts-plugin/doc/fix_coupling_pcdd.txt), read and
// checked once into one struct: every failure is LIGGGHTS' error->all naming the keyword.
#include <string>

#include "pcdd/coupling/socket_transport.hpp"

namespace LAMMPS_NS {
class Error;
}  // namespace LAMMPS_NS

namespace pcdd::liggghts {

struct CouplingPcddOptions {
  enum class Transport { socket, inprocess };
  enum class CheckMode { warn, error, off };
  Transport transport = Transport::socket;
  std::string endpoint;              // transport socket: an endpoint of coupling::transport_kinds()
  coupling::SocketOptions socket;    // connect_timeout, read_timeout
  std::string porosity_fix_id;       // without the f_ prefix; "" = none
  std::string drag_law;              // "" = learn from the peer
  std::string porosity_source;       // "" = learn from the peer; else cell | kernel
  std::string coupling_scheme;       // "" = learn from the peer; else sequential | concurrent
  CheckMode check = CheckMode::warn;
  double impact_velocity = 0.0;      // [m/s] (hertz); 0 = characteristicVelocity, else 1 m/s
  long progress_every = 0;           // coupling steps between progress lines; 0 = off
  double progress_wall = 10.0;       // wall seconds between progress lines; 0 = off
};

// arg[3..narg): the keywords after `fix ID group coupling/pcdd`.
CouplingPcddOptions read_coupling_pcdd_options(LAMMPS_NS::Error* error, int narg, char** arg);

}  // namespace pcdd::liggghts
