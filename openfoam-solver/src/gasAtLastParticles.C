#include "gasAtLastParticles.H"

namespace Foam
{
namespace pcddFoam
{

void gasAtLastParticles::store
(
    const ::pcdd::foam::ParticleSet& set,
    const UList<vector>& U,
    const UList<vector>& gradP,
    const UList<scalar>& nu,
    const UList<scalar>& epsCell,
    const UList<bool>& overlapsMesh
)
{
    // Copies of the caller's lists, taken (pcddFoam itself uses take()).
    List<vector> u(U), g(gradP);
    List<scalar> v(nu), e(epsCell);
    List<bool> o(overlapsMesh);
    take(set, u, g, v, e, o);
}


void gasAtLastParticles::take
(
    const ::pcdd::foam::ParticleSet& set,
    List<vector>& U,
    List<vector>& gradP,
    List<scalar>& nu,
    List<scalar>& epsCell,
    List<bool>& overlapsMesh
)
{
    U_.swap(U);
    gradP_.swap(gradP);
    nu_.swap(nu);
    epsCell_.swap(epsCell);
    overlaps_.swap(overlapsMesh);
    id_ = set.id;
    membership_ = set.membership;
    valid_ = !set.id.empty() && set.id.size() == set.size();
}


bool gasAtLastParticles::matches(const ::pcdd::foam::ParticleSet& set)
{
    if (!valid_ || set.id.size() != set.size() || set.id.empty()) return false;
    const std::size_t n = set.size();
    // The source says: the same particles in the same order as the stored step.
    if (set.membership == membership_ && id_.size() == n) return true;

    if (index_.build(id_)) return false;  // an id twice: not a usable list
    from_.resize(n);
    for (std::size_t j = 0; j < n; ++j)
    {
        const std::size_t i = index_.find(set.id[j]);
        if (i == ::pcdd::coupling::IdIndex::npos) return false;  // a new particle
        from_[j] = i;
    }
    const auto permute = [&](auto& list, auto& scratch)
    {
        if (list.empty()) return;
        scratch.setSize(label(n));
        for (std::size_t j = 0; j < n; ++j) scratch[label(j)] = list[label(from_[j])];
        list.transfer(scratch);
    };
    permute(U_, vScratch_);
    permute(gradP_, vScratch_);
    permute(nu_, sScratch_);
    permute(epsCell_, sScratch_);
    permute(overlaps_, bScratch_);
    id_ = set.id;
    membership_ = set.membership;
    return true;
}

} // End namespace pcddFoam
} // End namespace Foam
