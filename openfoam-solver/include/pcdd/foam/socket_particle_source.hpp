#pragma once
// Particles from a coupled DEM run (LIGGGHTS' fix coupling/pcdd) over a socket: the gas
// solver's side of the pcdd coupling (role "cfd", pcdd::coupling::Participant). It LISTENS;
// the DEM side connects. Per gas step:
//   particles()  receives the DEM's ParticleState at the start of the step (ids kept);
//   receive()    sends β, u, ∇p at each particle (FluidAtParticles, same ids and order), then
//                waits for the DEM's n steps and receives the drag impulse each particle got
//                (ExchangedMomentum, matched by id), available from impulse_received();
//                = send_gas() + await_impulses(), which the concurrent coupling scheme calls
//                apart: send_gas() before the gas solve, await_impulses() after it, so that
//                the DEM's n steps run while the gas solves (the messages are the same);
//   finish()     orderly goodbye after the last step.
// Plain C++ (no OpenFOAM types). Parallel: only the master process talks to the peer; the
// particle set and the impulses are broadcast through Replication::broadcast, so every process
// holds the same (replicated) data. Faults (peer lost, time-out, handshake mismatch, protocol)
// throw pcdd::coupling::CouplingError after telling the peer (abort).
#include <functional>
#include <limits>
#include <memory>
#include <cstdint>
#include <string>
#include <vector>

#include "pcdd/coupling/exchange_data.hpp"
#include "pcdd/coupling/id_index.hpp"

#include "pcdd/foam/particle_source.hpp"

namespace pcdd::coupling {
class Participant;
class Listener;
}  // namespace pcdd::coupling

namespace pcdd {
namespace foam {

struct SocketSourceSettings {
  std::string endpoint;        // an endpoint of coupling::transport_kinds(), e.g. tcp:HOST:PORT (port 0 = any free one) or unix:PATH
  std::string endpoint_file;   // written with the bound endpoint ("" = not written)
  double connect_timeout = 30.0;  // [s] wait for the DEM side to connect
  double read_timeout = 60.0;     // [s] wait for one message
  double cfd_time_step = 0.0;     // [s] the gas solver's fixed Δt
  std::string drag_law;           // pcdd::make_drag_law name the gas uses
  std::string porosity_source;    // "cell" or "kernel"
  // [s] the gas time at the start (runTime.value()), checked against the DEM's at the
  // handshake (CouplingSettings::start_time); NaN = not checked.
  // (Last, so that brace initialisers of the fields above still fit.)
  double start_time = std::numeric_limits<double>::quiet_NaN();
  // "sequential" or "concurrent" (pcddProperties couplingScheme), told to the DEM side at the
  // handshake.
  std::string coupling_scheme = "sequential";
};

// How the master process shares data with the others (default: one process).
struct Replication {
  bool master = true;
  // Replaces v on every process by the master's v (length included); empty = serial.
  std::function<void(std::vector<double>&)> broadcast;
};

class SocketParticleSource final : public ParticleSource {
 public:
  // Binds the listener (master) and writes the endpoint file; throws CouplingError.
  SocketParticleSource(SocketSourceSettings settings, Replication replication = {});
  ~SocketParticleSource() override;

  std::string describe() const override;
  const ParticleSet& particles(double time, double dt) override;
  void receive(const GasAtParticles& gas) override;
  void send_gas(const GasAtParticles& gas) override;
  void await_impulses() override;
  const std::vector<Vec3>* impulse_received() const override { return &impulse_; }
  void finish() override;

  const std::string& endpoint() const { return endpoint_; }  // master: bound endpoint
  // Known after the first particles() call (master).
  double dem_time_step() const { return dem_dt_; }
  int dem_steps_per_coupling() const { return steps_per_coupling_; }
  long coupling_steps() const { return steps_; }

 private:
  void connect_and_handshake();
  void receive_state();
  [[noreturn]] void fail(const std::string& why);
  void broadcast(std::vector<double>& v) const;

  SocketSourceSettings settings_;
  Replication replication_;
  std::string endpoint_;
  std::unique_ptr<coupling::Listener> listener_;
  std::unique_ptr<coupling::Participant> peer_;
  bool need_state_ = true;   // a new ParticleState is due (start, or after receive())
  bool finished_ = false;
  double dem_dt_ = 0.0;
  int steps_per_coupling_ = 0;
  long steps_ = 0;           // completed coupling steps
  std::vector<std::int64_t> ids_;  // ids of the current set (master)
  ParticleSet set_;
  std::vector<Vec3> impulse_;
  // Per-step buffers, kept so that a coupling step reuses their storage (no new allocation).
  coupling::IdIndex index_;             // id -> index in set_ (master)
  std::vector<double> packed_state_;    // broadcast of the state: n, then 8 values per particle
  std::vector<double> packed_impulse_;  // broadcast of the impulses: 3 per particle
  // The messages from the DEM side, read in place in peer_'s receive buffers (master).
  coupling::ParticleStateView state_;
  coupling::ExchangedMomentumView momentum_;
};

}  // namespace foam
}  // namespace pcdd
