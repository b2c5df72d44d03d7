/*---------------------------------------------------------------------------*\
  pcdd — the gas after a step at that step's particles, for the concurrent
  coupling scheme (doc/design.md "Two coupling schemes")

  With couplingScheme concurrent the DEM waits, at the start of each gas step,
  for β_i and the gas at its particles. Mapping the new particle state onto the
  mesh first (cells, overlap weights) would keep it waiting for that too. So the
  gas interpolated at the end of step k at the particles of step k is kept here,
  and step k+1 sends it at once when it holds the gas for every particle of the
  new state: the same particles, or fewer (some removed), in any order — matched
  by id. A new particle (or a source without ids) needs the mapping first.
  Whether an entry is used depends only on which particles exist, not on the
  order the DEM's processes send them in: results do not depend on the DEM's
  decomposition.
\*---------------------------------------------------------------------------*/

#ifndef pcddGasAtLastParticles_H
#define pcddGasAtLastParticles_H

#include "List.H"
#include "vector.H"
#include "pcdd/coupling/id_index.hpp"
#include "pcdd/foam/particle_source.hpp"

#include <cstdint>
#include <vector>

namespace Foam
{
namespace pcddFoam
{

class gasAtLastParticles
{
public:

    //- After a step: u, ∇p, ν (and ε of the cells, empty unless a law is fed it) at its
    //  particles, and whether each overlapped a cell.
    void store
    (
        const ::pcdd::foam::ParticleSet& set,
        const UList<vector>& U,
        const UList<vector>& gradP,
        const UList<scalar>& nu,
        const UList<scalar>& epsCell,
        const UList<bool>& overlapsMesh
    );

    //- The same, taking the lists' storage instead of copying it: each is swapped with the
    //  one kept from the step before, so the caller gets that one back, contents unspecified
    //  (it rewrites them in the next step).
    void take
    (
        const ::pcdd::foam::ParticleSet& set,
        List<vector>& U,
        List<vector>& gradP,
        List<scalar>& nu,
        List<scalar>& epsCell,
        List<bool>& overlapsMesh
    );

    //- Nothing usable (a write time: a resumed run starts without it).
    void clear() { valid_ = false; }

    //- Whether the gas is known at every particle of set; if so, the lists below are
    //  put into set's order.
    bool matches(const ::pcdd::foam::ParticleSet& set);

    const List<vector>& U() const { return U_; }
    const List<vector>& gradP() const { return gradP_; }
    const List<scalar>& nu() const { return nu_; }
    const List<scalar>& epsCell() const { return epsCell_; }
    bool overlapsMesh(label i) const { return overlaps_[i]; }

private:

    List<vector> U_, gradP_;
    List<scalar> nu_, epsCell_;
    List<bool> overlaps_;
    std::vector<std::int64_t> id_;
    std::size_t membership_ = 0;
    bool valid_ = false;

    // Matching by id (kept across steps: no allocation per step).
    ::pcdd::coupling::IdIndex index_;
    std::vector<std::size_t> from_;
    List<vector> vScratch_;
    List<scalar> sScratch_;
    List<bool> bScratch_;
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
