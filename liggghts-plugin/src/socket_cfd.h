#pragma once
// The socket transport of fix coupling/pcdd seen through the in-process interface
// (pcdd/coupling/cfd_in_process.hpp), so that the fix has one exchange path for both transports.
// Rank 0 is the pcdd::coupling::Participant that talks to the CFD program: each call gathers the
// ranks' particles to rank 0 (MPI_Gatherv, rank order), exchanges with the peer, and scatters the
// reply back (matched by particle ID, so every rank gets the data of ITS particles in ITS order).
// Every call is collective; a fault on rank 0 is broadcast, so every rank throws the same
// CouplingError (the contract of CfdInProcess).
#include <mpi.h>

#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "pcdd/coupling/exchange_data.hpp"
#include "pcdd/coupling/socket_transport.hpp"
#include "pcdd_liggghts/in_process.hpp"

namespace pcdd::coupling {
class Participant;
}

namespace pcdd::liggghts {

class SocketCfd final : public coupling::CfdInProcess {
 public:
  // screen: rank 0's LIGGGHTS screen for the "connecting to" line (may be null).
  SocketCfd(MPI_Comm world, std::string endpoint, coupling::SocketOptions options, FILE* screen);
  ~SocketCfd() override;

  coupling::CouplingSettings handshake(const coupling::CouplingSettings& dem) override;
  void advance(const coupling::ParticleState& local, coupling::FluidAtParticles& out) override;
  void exchanged(const coupling::ExchangedMomentum& local) override;
  void finalize() override;
  void abort(const std::string& why) noexcept override;

 private:
  void advance_serial(const coupling::ParticleState& local, coupling::FluidAtParticles& out);
  // The reply's values in the order of ids (rank 0); ProtocolError if one is missing.
  void in_order_of(const std::vector<std::int64_t>& ids, const coupling::FluidAtParticles& fl,
                   std::vector<double>& beta, std::vector<double>& u, std::vector<double>& grad);
  // Rank 0's outcome of a peer interaction, broadcast: throws CouplingError on every rank.
  void agree(bool ok, const std::string& why) const;

  MPI_Comm world_;
  int me_ = 0, nprocs_ = 1;
  std::string endpoint_;
  coupling::SocketOptions options_;
  FILE* screen_;
  std::unique_ptr<coupling::Participant> participant_;  // rank 0 only
  // Per-step buffers, kept so that each coupling step reuses their storage.
  std::vector<int> counts_, n_, displ_;  // particles per rank, gather/scatter layout
  coupling::ParticleState state_;         // rank 0: every rank's particles, gathered
  coupling::FluidAtParticles fluid_;      // rank 0: the peer's reply
  std::vector<double> beta_, u_, grad_;   // rank 0: the reply in gathered order
  std::unordered_map<std::int64_t, std::size_t> where_;  // rank 0: id -> index in the reply
  coupling::ExchangedMomentum momentum_;  // rank 0: the impulses, gathered
};

}  // namespace pcdd::liggghts
