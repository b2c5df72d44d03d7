#include "pcdd/foam/socket_particle_source.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <utility>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/number_text.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/transport_registry.hpp"

namespace pcdd {
namespace foam {

namespace {

// Fields of one particle in the broadcast of a ParticleSet: x y z vx vy vz d eps, and the id
// (its 8 bytes in a double's slot).
constexpr std::size_t kStateFields = 9;
// The set's positions, velocities and impulses are copied from and to the messages' x,y,z
// arrays as bytes.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three contiguous doubles");
static_assert(sizeof(std::int64_t) == sizeof(double), "an id fits a double's slot");

}  // namespace

SocketParticleSource::SocketParticleSource(SocketSourceSettings settings, Replication replication)
    : settings_(std::move(settings)), replication_(std::move(replication)) {
  if (!replication_.master) return;
  // With the run's token (coupling/include/pcdd/coupling/run_token.hpp): only a DEM side
  // that knows it is accepted; its file is written before the endpoint file below.
  listener_ = coupling::listen_endpoint(settings_.endpoint, true);
  endpoint_ = listener_->endpoint();
  std::printf("pcddFoam: the run's token for %s is in %s (readable by this user only)\n",
              endpoint_.c_str(), listener_->run_token_file().c_str());
  if (!settings_.endpoint_file.empty()) {
    // Written to a temporary name and renamed, so a reader never sees half a line.
    const std::string tmp = settings_.endpoint_file + ".tmp";
    {
      std::ofstream out(tmp);
      out << endpoint_ << "\n";
      if (!out) throw coupling::CouplingError("cannot write the endpoint file '" + tmp + "'");
    }
    if (std::rename(tmp.c_str(), settings_.endpoint_file.c_str()) != 0)
      throw coupling::CouplingError("cannot rename '" + tmp + "' to '" +
                                    settings_.endpoint_file + "'");
  }
}

SocketParticleSource::~SocketParticleSource() {
  // A run that stops without finish() (an error elsewhere) tells the peer, so it stops too.
  if (peer_ && !finished_) peer_->abort("the gas solver stopped before the end of the coupled run");
}

std::string SocketParticleSource::describe() const {
  return "coupled DEM (fix coupling/pcdd) over the socket " +
         (endpoint_.empty() ? settings_.endpoint : endpoint_);
}

void SocketParticleSource::fail(const std::string& why) {
  if (peer_) peer_->abort(why);
  finished_ = true;
  throw coupling::CouplingError(why);
}

void SocketParticleSource::broadcast(std::vector<double>& v) const {
  if (replication_.broadcast) replication_.broadcast(v);
}

void SocketParticleSource::connect_and_handshake() {
  coupling::CouplingSettings mine;
  mine.role = "cfd";
  mine.cfd_time_step = settings_.cfd_time_step;
  mine.start_time = settings_.start_time;
  mine.drag_law = settings_.drag_law;
  mine.porosity_source = settings_.porosity_source;
  mine.coupling_scheme = settings_.coupling_scheme;
  coupling::SocketOptions options;
  options.connect_timeout = settings_.connect_timeout;
  options.read_timeout = settings_.read_timeout;
  std::printf("pcddFoam: waiting for the DEM side at %s (connect time-out %g s)\n",
              endpoint_.c_str(), settings_.connect_timeout);
  std::fflush(stdout);
  peer_ = std::make_unique<coupling::Participant>(mine, listener_->accept(options));
  listener_.reset();
  const coupling::CouplingSettings& agreed = peer_->handshake();
  dem_dt_ = agreed.dem_time_step;
  steps_per_coupling_ = peer_->dem_steps_per_coupling();
  std::printf("pcddFoam: coupled with the DEM side: DEM step %g s, %d DEM steps per gas step, "
              "drag law %s, porosity %s, coupling scheme %s\n",
              dem_dt_, steps_per_coupling_, agreed.drag_law.c_str(),
              agreed.porosity_source.c_str(), agreed.coupling_scheme.c_str());
  std::fflush(stdout);
}

void SocketParticleSource::receive_state() {
  std::vector<double>& packed = packed_state_;
  // Serial (no broadcast): the message is copied straight into the particle set, each array
  // once (a memcpy: the set's Vec3 arrays have the message's x,y,z layout). Replicated over
  // processes: packed (n, the membership counter, 9 values per particle), broadcast and
  // unpacked on every process.
  const bool replicated = static_cast<bool>(replication_.broadcast);
  std::size_t n = 0;
  if (replication_.master) {
    try {
      if (!peer_) connect_and_handshake();
      coupling::ParticleStateView& s = state_;
      peer_->receive(s);
      n = s.size();
      // id -> index, also used by await_impulses() to match the reply; a second id is an
      // error. The same ids in the same order as the last step (the usual case: the DEM
      // re-orders its atoms only now and then) leave the index as it is, and had no
      // duplicate then.
      const bool same_ids =
          n == ids_.size() &&
          (n == 0 || std::memcmp(s.id, ids_.data(), n * sizeof(std::int64_t)) == 0);
      if (!same_ids) {
        ids_.resize(n);
        if (n) std::memcpy(ids_.data(), s.id, n * sizeof(std::int64_t));
        if (const auto twice = index_.build(ids_)) {
          ids_.clear();
          throw coupling::ProtocolError("particle id " + std::to_string(*twice) +
                                        " twice in one particle state");
        }
      }
      if (!same_ids) ++set_.membership;
      if (replicated) {
        packed.resize(2 + kStateFields * n);
        packed[0] = static_cast<double>(n);
        packed[1] = static_cast<double>(set_.membership);
        for (std::size_t i = 0; i < n; ++i) {
          double* p = &packed[2 + kStateFields * i];
          std::memcpy(p, s.position + 3 * sizeof(double) * i, 3 * sizeof(double));
          std::memcpy(p + 3, s.velocity + 3 * sizeof(double) * i, 3 * sizeof(double));
          std::memcpy(p + 6, s.diameter + sizeof(double) * i, sizeof(double));
          std::memcpy(p + 7, s.porosity + sizeof(double) * i, sizeof(double));
          std::memcpy(p + 8, &ids_[i], sizeof(double));  // the id's bytes
        }
      } else {
        set_.position.resize(n);
        set_.velocity.resize(n);
        set_.diameter.resize(n);
        set_.kernel_porosity.resize(n);
        if (!same_ids) set_.id = ids_;
        if (n) {
          std::memcpy(set_.position.data(), s.position, n * sizeof(Vec3));
          std::memcpy(set_.velocity.data(), s.velocity, n * sizeof(Vec3));
          std::memcpy(set_.diameter.data(), s.diameter, n * sizeof(double));
          std::memcpy(set_.kernel_porosity.data(), s.porosity, n * sizeof(double));
        }
      }
    } catch (const coupling::HandshakeMismatch&) {
      // The peer has seen the same mismatch and stops by itself.
      finished_ = true;
      throw;
    } catch (const coupling::CouplingError& e) {
      std::string why = e.what();
      if (why.find("got 'goodbye'") != std::string::npos)
        why += " (the DEM side ended the coupled run after " + std::to_string(steps_) +
               " coupling steps; the gas solver has more time steps to go)";
      fail(why);
    }
  }
  if (replicated) {
    broadcast(packed);
    n = static_cast<std::size_t>(packed.at(0));
    set_.membership = static_cast<std::size_t>(packed.at(1));
    set_.position.resize(n);
    set_.velocity.resize(n);
    set_.diameter.resize(n);
    set_.kernel_porosity.resize(n);
    set_.id.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = &packed[2 + kStateFields * i];
      set_.position[i] = {p[0], p[1], p[2]};
      set_.velocity[i] = {p[3], p[4], p[5]};
      set_.diameter[i] = p[6];
      set_.kernel_porosity[i] = p[7];
      std::memcpy(&set_.id[i], p + 8, sizeof(double));
    }
  }
  ++set_.revision;  // the particles moved
  // Every entry is written by await_impulses() before impulse_received() is read.
  impulse_.resize(n);
  need_state_ = false;
}

const ParticleSet& SocketParticleSource::particles(double, double dt) {
  if (!(std::abs(dt - settings_.cfd_time_step) <= 1e-12 * settings_.cfd_time_step)) {
    fail("the gas time step changed from " + number_text(settings_.cfd_time_step) + " s to " +
         number_text(dt) + " s; a coupled run needs a fixed time step");
  }
  if (need_state_) receive_state();
  return set_;
}

void SocketParticleSource::receive(const GasAtParticles& gas) {
  send_gas(gas);
  await_impulses();
}

void SocketParticleSource::send_gas(const GasAtParticles& gas) {
  if (!replication_.master) return;
  const std::size_t n = set_.size();
  try {
    if (gas.beta.size() != n || gas.gas_velocity.size() != n || gas.grad_p.size() != n)
      throw coupling::CouplingError("gas data for " + std::to_string(gas.beta.size()) +
                                    " particles, the state has " + std::to_string(n));
    // Encoded from the gas's own arrays (the bytes of a FluidAtParticles with these values).
    coupling::FluidAtParticlesView f;
    f.n = n;
    f.id = ids_.data();
    f.beta = gas.beta.data();
    f.gas_velocity = gas.gas_velocity.data();
    f.pressure_gradient = gas.grad_p.data();
    peer_->send(f);
  } catch (const coupling::CouplingError& e) {
    fail(e.what());
  }
}

void SocketParticleSource::await_impulses() {
  const std::size_t n = set_.size();
  std::vector<double>& packed = packed_impulse_;
  const bool replicated = static_cast<bool>(replication_.broadcast);
  bool direct = false;  // impulse_ written here (serial, the reply in the state's order)
  if (replication_.master) {
    try {
      coupling::ExchangedMomentumView& m = momentum_;
      peer_->receive(m);
      if (!replicated && m.size() == n &&
          (n == 0 || std::memcmp(m.id, ids_.data(), n * sizeof(std::int64_t)) == 0)) {
        // The usual reply: every particle once, in the order of the state. The numbers of
        // the general path below (0 + I, the accumulation into zeroed entries).
        double* out = n ? impulse_[0].data() : nullptr;
        for (std::size_t j = 0; j < 3 * n; ++j) {
          double v;
          std::memcpy(&v, m.impulse + sizeof(double) * j, sizeof v);
          out[j] = 0.0 + v;
        }
        direct = true;
      } else {
        // A particle missing from the reply (deleted on the DEM side) received nothing. The
        // reply usually lists the particles in the order of the state (no lookup needed).
        packed.assign(3 * n, 0.0);
        for (std::size_t j = 0; j < m.size(); ++j) {
          std::int64_t id;
          std::memcpy(&id, m.id + sizeof id * j, sizeof id);
          const std::size_t i =
              j < n && ids_[j] == id ? j : index_.find(id);  // index_: receive_state()
          if (i == coupling::IdIndex::npos)
            throw coupling::ProtocolError("momentum for particle id " + std::to_string(id) +
                                          ", which was not in the coupling step's state");
          for (int k = 0; k < 3; ++k) {
            double v;
            std::memcpy(&v, m.impulse + sizeof(double) * (3 * j + k), sizeof v);
            packed[3 * i + k] += v;
          }
        }
      }
    } catch (const coupling::CouplingError& e) {
      fail(e.what());
    }
  }
  if (!direct) {
    broadcast(packed);
    if (packed.size() != 3 * n) throw coupling::CouplingError("impulse broadcast of the wrong size");
    for (std::size_t i = 0; i < n; ++i) impulse_[i] = {packed[3 * i], packed[3 * i + 1], packed[3 * i + 2]};
  }
  ++steps_;
  need_state_ = true;
}

void SocketParticleSource::finish() {
  if (!replication_.master || finished_ || !peer_) return;
  try {
    peer_->finalize();
    finished_ = true;
  } catch (const coupling::CouplingError& e) {
    std::string why = e.what();
    if (why.find("got 'particles'") != std::string::npos)
      why += " (the DEM side runs more coupling steps than the gas solver's " +
             std::to_string(steps_) + ")";
    fail(why);
  }
}

}  // namespace foam
}  // namespace pcdd
