#include "socket_cfd.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/mpi_idle_wait.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/transport_registry.hpp"

namespace pcdd::liggghts {
namespace {

// Value counts and displacements per rank for `per` values per atom; returns the total.
int gatherv_layout(const std::vector<int>& counts, int per, std::vector<int>& n,
                   std::vector<int>& displ) {
  const int nprocs = static_cast<int>(counts.size());
  n.assign(nprocs, 0);
  displ.assign(nprocs, 0);
  int total = 0;
  for (int p = 0; p < nprocs; ++p) {
    n[p] = counts[p] * per;
    displ[p] = total;
    total += n[p];
  }
  return total;
}

MPI_Datatype mpi_type(const double*) { return MPI_DOUBLE; }
MPI_Datatype mpi_type(const std::int64_t*) { return MPI_INT64_T; }

// Gathers `per` values per atom from every rank to rank 0 (counts are atoms per rank) into
// `all` (kept by the caller; resized on rank 0 only).
template <class T>
void gather_to_root(const std::vector<T>& mine, int per, const std::vector<int>& counts,
                    MPI_Comm world, int me, std::vector<int>& n, std::vector<int>& displ,
                    std::vector<T>& all) {
  const int total = gatherv_layout(counts, per, n, displ);
  all.resize(me == 0 ? total : 0);
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), mpi_type(mine.data()), all.data(),
              n.data(), displ.data(), mpi_type(mine.data()), 0, world);
}

void scatter_from_root(const std::vector<double>& all, int per, const std::vector<int>& counts,
                       int mine, MPI_Comm world, std::vector<int>& n, std::vector<int>& displ,
                       std::vector<double>& out) {
  gatherv_layout(counts, per, n, displ);
  out.resize(static_cast<std::size_t>(mine) * per);
  MPI_Scatterv(all.data(), n.data(), displ.data(), MPI_DOUBLE, out.data(), mine * per,
               MPI_DOUBLE, 0, world);
}

// A peer's goodbye in the middle of the run: why that can happen.
std::string with_goodbye_hint(std::string why) {
  if (why.find("got 'goodbye'") != std::string::npos)
    why += " (the peer ended the coupled run: it was given fewer coupling steps than this run "
           "needs)";
  return why;
}

// Each rank's count on rank 0, into `counts` (kept by the caller).
void counts_on_root(int mine, MPI_Comm world, int nprocs, std::vector<int>& counts) {
  counts.resize(nprocs);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
}

}  // namespace

SocketCfd::SocketCfd(MPI_Comm world, std::string endpoint, coupling::SocketOptions options,
                     FILE* screen)
    : world_(world), endpoint_(std::move(endpoint)), options_(options), screen_(screen) {
  MPI_Comm_rank(world_, &me_);
  MPI_Comm_size(world_, &nprocs_);
}

SocketCfd::~SocketCfd() = default;

void SocketCfd::agree(bool ok, const std::string& why) const {
  // The other ranks have waited here while rank 0 talked to the CFD side: they sleep rather
  // than spin in the broadcast (mpi_idle_wait.hpp).
  coupling::wait_for_root_idle(world_);
  int flag = ok ? 1 : 0;
  MPI_Bcast(&flag, 1, MPI_INT, 0, world_);
  if (flag) return;
  int len = static_cast<int>(why.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, world_);
  std::string text(why);
  text.resize(len);
  MPI_Bcast(&text[0], len, MPI_CHAR, 0, world_);
  throw coupling::CouplingError(text);
}

coupling::CouplingSettings SocketCfd::handshake(const coupling::CouplingSettings& dem) {
  bool ok = true;
  std::string why;
  std::vector<std::uint8_t> agreed;
  if (me_ == 0) {
    try {
      if (screen_) fprintf(screen_, "fix coupling/pcdd: connecting to %s\n", endpoint_.c_str());
      participant_ = std::make_unique<coupling::Participant>(
          dem, coupling::connect_endpoint(endpoint_, options_));
      agreed = coupling::encode_settings(participant_->handshake());
    } catch (const coupling::CouplingError& e) {
      ok = false;
      why = e.what();
    }
  }
  agree(ok, why);
  int size = static_cast<int>(agreed.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, world_);
  agreed.resize(size);
  MPI_Bcast(agreed.data(), size, MPI_UNSIGNED_CHAR, 0, world_);
  return coupling::decode_settings(agreed);
}

void SocketCfd::advance(const coupling::ParticleState& local, coupling::FluidAtParticles& out) {
  const int mine = static_cast<int>(local.size());
  if (nprocs_ == 1) {
    advance_serial(local, out);
    return;
  }
  std::vector<int>& counts = counts_;
  counts_on_root(mine, world_, nprocs_, counts);
  MPI_Bcast(counts.data(), nprocs_, MPI_INT, 0, world_);
  coupling::ParticleState& s = state_;
  gather_to_root(local.id, 1, counts, world_, me_, n_, displ_, s.id);
  gather_to_root(local.position, 3, counts, world_, me_, n_, displ_, s.position);
  gather_to_root(local.velocity, 3, counts, world_, me_, n_, displ_, s.velocity);
  gather_to_root(local.diameter, 1, counts, world_, me_, n_, displ_, s.diameter);
  gather_to_root(local.porosity, 1, counts, world_, me_, n_, displ_, s.porosity);

  // Rank 0: send, receive, and put the reply in the order the particles were gathered.
  std::vector<double>& beta = beta_;
  std::vector<double>& u = u_;
  std::vector<double>& grad = grad_;
  bool ok = true;
  std::string why;
  if (me_ == 0) {
    try {
      participant_->send(s);
      coupling::FluidAtParticles& fl = fluid_;
      participant_->receive(fl);
      const std::size_t n = s.size();
      if (fl.size() == n && fl.id == s.id) {
        // The usual reply: the particles in the order sent (no id lookup needed).
        beta = fl.beta;
        u = fl.gas_velocity;
        grad = fl.pressure_gradient;
      } else {
        in_order_of(s.id, fl, beta, u, grad);
      }
    } catch (const coupling::CouplingError& e) {
      ok = false;
      why = with_goodbye_hint(e.what());
    }
  }
  agree(ok, why);
  // Into the caller's reply (kept by the fix from step to step).
  out.id = local.id;
  scatter_from_root(beta, 1, counts, mine, world_, n_, displ_, out.beta);
  scatter_from_root(u, 3, counts, mine, world_, n_, displ_, out.gas_velocity);
  scatter_from_root(grad, 3, counts, mine, world_, n_, displ_, out.pressure_gradient);
}

void SocketCfd::advance_serial(const coupling::ParticleState& local,
                               coupling::FluidAtParticles& out) {
  // One DEM process: the fix's state is the message (no gather), and the reply goes straight
  // into the caller's (no scatter): moved when in the order sent (the usual reply), else put
  // into that order by id.
  try {
    participant_->send(local);
    coupling::FluidAtParticles& fl = fluid_;
    participant_->receive(fl);
    const std::size_t n = local.size();
    if (fl.size() == n && fl.id == local.id) {
      out.id.swap(fl.id);
      out.beta.swap(fl.beta);
      out.gas_velocity.swap(fl.gas_velocity);
      out.pressure_gradient.swap(fl.pressure_gradient);
      return;
    }
    in_order_of(local.id, fl, out.beta, out.gas_velocity, out.pressure_gradient);
    out.id = local.id;
  } catch (const coupling::CouplingError& e) {
    throw coupling::CouplingError(with_goodbye_hint(e.what()));
  }
}

void SocketCfd::in_order_of(const std::vector<std::int64_t>& ids,
                            const coupling::FluidAtParticles& fl, std::vector<double>& beta,
                            std::vector<double>& u, std::vector<double>& grad) {
  std::unordered_map<std::int64_t, std::size_t>& where = where_;
  where.clear();
  for (std::size_t j = 0; j < fl.size(); ++j) where[fl.id[j]] = j;
  const std::size_t n = ids.size();
  beta.resize(n);
  u.resize(3 * n);
  grad.resize(3 * n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto it = where.find(ids[j]);
    if (it == where.end())
      throw coupling::ProtocolError("the peer sent no gas data for particle id " +
                                    std::to_string(ids[j]));
    const std::size_t q = it->second;
    beta[j] = fl.beta[q];
    for (int k = 0; k < 3; ++k) {
      u[3 * j + k] = fl.gas_velocity[3 * q + k];
      grad[3 * j + k] = fl.pressure_gradient[3 * q + k];
    }
  }
}

void SocketCfd::exchanged(const coupling::ExchangedMomentum& local) {
  if (nprocs_ == 1) {
    // One DEM process: the fix's list is the message.
    try {
      participant_->send(local);
    } catch (const coupling::CouplingError& e) {
      throw coupling::CouplingError(e.what());
    }
    return;
  }
  std::vector<int>& counts = counts_;
  counts_on_root(static_cast<int>(local.size()), world_, nprocs_, counts);
  coupling::ExchangedMomentum& m = momentum_;
  gather_to_root(local.id, 1, counts, world_, me_, n_, displ_, m.id);
  gather_to_root(local.impulse, 3, counts, world_, me_, n_, displ_, m.impulse);
  bool ok = true;
  std::string why;
  if (me_ == 0) {
    try {
      participant_->send(m);
    } catch (const coupling::CouplingError& e) {
      ok = false;
      why = e.what();
    }
  }
  agree(ok, why);
}

void SocketCfd::finalize() {
  bool ok = true;
  std::string why;
  if (me_ == 0 && participant_) {
    try {
      participant_->finalize();
    } catch (const coupling::CouplingError& e) {
      ok = false;
      why = e.what();
    }
  }
  agree(ok, why);
}

void SocketCfd::abort(const std::string& why) noexcept {
  if (!participant_) return;
  participant_->abort(why);
  participant_.reset();
}

}  // namespace pcdd::liggghts
