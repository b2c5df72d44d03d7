/*---------------------------------------------------------------------------*\
  pcdd — particle <-> mesh operations of the gas solver (issue 4, doc/design.md §1.4)

  Each particle i gets overlap weights w_ic over the cells c it overlaps, with
  Σ_c w_ic = 1 over all processes:
    quasi-2D (one cell thick in z, empty front/back, axis-aligned box cells):
        w_ic = |disc_i ∩ cell_c| / Σ_c' |disc_i ∩ cell_c'|  (exact areas,
        pcdd::DiscOverlap: disc_rectangle_overlap_area's numbers); the cell's
        coupling volume is its x-y area times the slab thickness t (doc/design.md §2: t = d_p);
    3D: the sphere is sampled by a regular grid of points (samplesPerDiameter³
        in its bounding cube, those inside the sphere kept); w_ic = share of
        the samples found in cell c (a volume-weighted overlap).
  The same weights give
    * the cell porosity: 2D area porosity ε2D_c = 1 − Σ_i w_ic π r_i² / A_c,
      turned into a 3D-equivalent one with pcdd::porosity_2d_to_3d;
      3D: ε_c = 1 − Σ_i w_ic V_i / V_c;
    * the deposition of per-particle quantities onto cells: Σ_i w_ic q_i;
    * the average of a cell field at a particle: Σ_c w_ic f_c (the adjoint of
      deposition, which makes the implicit drag conserve momentum exactly).

  Parallel, two modes:
    replicated (default; file and socket sources): every process holds the
        same particle list and works on its own cells; per-particle sums are
        reduced over all processes;
    distributed (setDistributed; the in-process source): each process holds
        copies of only the particles near its cells; a per-particle sum is this
        process's partial, combined over the copies of that particle by the
        source (pcdd::foam::DistributedParticles), so every copy sees the same
        total; global diagnostics count each particle's primary copy once.
    With one process both modes do the same arithmetic.
\*---------------------------------------------------------------------------*/

#ifndef pcddParticleMeshCoupling_H
#define pcddParticleMeshCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "pcdd/foam/particle_source.hpp"
#include "pcdd/foam/distributed_particles.hpp"

#include <vector>

namespace Foam
{
namespace pcddFoam
{

class particleMeshCoupling
{
public:

    struct porosityStats
    {
        label clampedCells = 0;        // cells raised to alphaMin
        scalar solidVolumeCells = 0;   // Σ_c (1 − ε_c^raw) V'_c (2D: area porosity)
        scalar solidVolumeParticles = 0;  // Σ_i V_i (2D: π r_i² t)
        label particlesOutside = 0;    // particles overlapping no cell at all
    };

    particleMeshCoupling(const fvMesh& mesh, const dictionary& dict);

    //- Switch to the distributed mode (before the first update); dist must
    //  outlive this object.
    void setDistributed(const ::pcdd::foam::DistributedParticles* dist)
    {
        dist_ = dist;
    }
    bool distributed() const { return dist_ != nullptr; }

    bool quasi2D() const { return quasi2D_; }
    scalar slabThickness() const { return slab_; }

    //- Recompute the overlap weights (only when the set's positions changed).
    void update(const ::pcdd::foam::ParticleSet& particles);

    label nParticles() const { return nParticles_; }
    // Whether particle i overlaps some cell of the mesh (on any process) since the last
    // update(); a particle that does not has no gas: no drag, no porosity, no deposition.
    bool overlapsMesh(label i) const { return total_[i] > 0; }

    //- Cell porosity from the overlaps. alpha2D (quasi-2D only; may be null)
    //  receives the area porosity. Cells below alphaMin are clamped (counted).
    porosityStats porosity
    (
        volScalarField& alpha,
        volScalarField* alpha2D,
        scalar alphaMin
    ) const;

    //- Overlap-weighted average of a cell field at every particle (global).
    List<scalar> average(const volScalarField& f) const;
    List<vector> average(const volVectorField& f) const;

    //- Several averages with one reduction over processes (the same numbers
    //  as separate average() calls; fewer messages per step).
    void average
    (
        const volVectorField& u, List<vector>& ui,
        const volScalarField& a, List<scalar>& ai,
        const volScalarField& b, List<scalar>& bi
    ) const;
    void average
    (
        const volVectorField& u, List<vector>& ui,
        const volVectorField& g, List<vector>& gi
    ) const;
    void average
    (
        const volVectorField& u, List<vector>& ui,
        const volScalarField& b, List<scalar>& bi
    ) const;

    //- Deposit per-particle values: result_c = Σ_i w_ic q_i (local cells).
    void deposit(const UList<scalar>& q, scalarField& cells) const;
    void deposit(const UList<vector>& q, vectorField& cells) const;
    //- Both at once (one pass over the weights; the same numbers as two deposits).
    void deposit
    (
        const UList<scalar>& q, scalarField& cells,
        const UList<vector>& qv, vectorField& cellsV
    ) const;

    //- The same for one particle, inside the caller's own loop over the particles (no pass of
    //  its own): called for i = 0, 1, ... in order, the numbers of deposit() (each cell's sums
    //  in the same order).
    void depositParticle(label i, const vector& q, vectorField& cells) const
    {
        for (label e = start_[i]; e < start_[i + 1]; ++e)
            cells[cell_[e]] += weight_[e]*q;
    }
    void depositParticle
    (
        label i, scalar q, scalarField& cells, const vector& qv, vectorField& cellsV
    ) const
    {
        for (label e = start_[i]; e < start_[i + 1]; ++e)
        {
            const scalar w = weight_[e];
            const label c = cell_[e];
            cells[c] += w*q;
            cellsV[c] += w*qv;
        }
    }

    //- Σ_i q_i over all particles, each counted once (global, every process), taken inside
    //  the caller's own loop over the particles (no pass of its own): add q_i where counted(i),
    //  then reduceParticleSum.
    bool counted(label i) const { return !dist_ || dist_->primary(i); }
    void reduceParticleSum(vector& s) const { if (dist_) reduce(s, sumOp<vector>()); }

    //- Volume each cell has for the coupling: V_c (3D), A_c t (quasi-2D).
    const scalarField& couplingVolume() const { return Vcoupling_; }

    //- Volume of particle i as the porosity sees it: π d³/6 (3D), π d² t / 4 (2D).
    scalar particleVolume(scalar d) const;

private:

    void cellBoxes();
    void checkQuasi2DMesh(const dictionary& dict);
    void buildBins();
    //- The grid lookup below, when the local cells are a tensor-product grid of boxes.
    void buildGrid();
    //- Cells whose bounding box overlaps [lo, hi] (quasi-2D: x-y only), in ascending order.
    void candidateCells(const point& lo, const point& hi, DynamicList<label>& cells) const;
    //- On a grid: the slot ranges [i0[k], i1[k]] of the grid's n[k] slots per direction that
    //  the box [lo, hi] overlaps (candidateCells' cells are their slots); false: none.
    bool gridRanges
    (
        const point& lo, const point& hi, label i0[3], label i1[3], label n[3]
    ) const;
    //- update()'s loop over the particles: the quasi-2D grid with ascending cell labels
    //  (blockMesh meshes: the riser), and any other mesh. local: serial, not distributed
    //  (weights normalised in the loop).
    //  faceBatch: the particles across one grid line through pcdd::disc_half_plane_areas.
    void updateGrid2D
    (
        const ::pcdd::foam::ParticleSet& particles, bool local, bool faceBatch
    );
    void updateGeneral(const ::pcdd::foam::ParticleSet& particles, bool local);
    //- Cell among `cand` that holds p, or -1.
    label containingCell(const point& p, const DynamicList<label>& cand) const;
    // On a grid: the cell whose box holds the box [lo, hi] whole (a particle that overlaps
    // that cell only: its weight there is 1 whatever the overlap geometry), or -1.
    label gridCellHolding(const point& lo, const point& hi) const;

    //- Per-particle sums over processes (both modes), in place.
    void combine(scalar* values, label n, int width) const;
    //- The same for several per-particle lists at once: (data, components).
    void combineColumns(const List<std::pair<scalar*, int>>& columns) const;
    //- The two-field averages: the velocity and one more field in one pass.
    template<class Type>
    void averageWithVelocity
    (
        const volVectorField& u, List<vector>& ui,
        const GeometricField<Type, fvPatchField, volMesh>& b, List<Type>& bi
    ) const;

    const fvMesh& mesh_;
    const ::pcdd::foam::DistributedParticles* dist_ = nullptr;
    bool quasi2D_ = true;
    scalar slab_ = 0;          // slab thickness t (quasi-2D)
    label samples_ = 6;        // samples per diameter (3D)

    // cell bounding boxes; boxCells_: every cell is its bounding box
    pointField bbMin_, bbMax_;
    bool boxCells_ = false;
    scalarField area_;        // quasi-2D: x-y area of each cell
    scalarField Vcoupling_;

    // uniform bins over the local cells' bounding box (quasi-2D: one bin in z)
    point b0_ = Zero;
    vector bd_ = vector::one;
    label nb_[3] = {0, 0, 0};
    labelListList bins_;

    // Tensor-product grid of the local cells (blockMesh-type meshes): every cell is the box
    // [edges_[k][i_k], edges_[k][i_k + 1]] in each direction k, every grid slot holds one cell,
    // edges strictly increasing and equal to the cells' box bounds to within tol_ (1e-9 of the
    // extent: the points of one grid line can differ in their last bits on blockMesh meshes
    // written with 17 digits, as the riser's). Then the cells a particle's box overlaps
    // follow from index ranges per direction (candidateCells) instead of the bins' candidate
    // lists and their sort/unique, and a particle inside one cell is found without them
    // (gridCellHolding); the set and its order are the bins' (up to slivers of tol_).
    // Quasi-2D: z not indexed.
    bool grid_ = false;
    bool gridAscending_ = false;  // cell labels ascend with the slots (blockMesh)
    std::vector<scalar> edges_[3];
    labelList gridCell_;       // slot (k*ny + j)*nx + i -> cell
    scalar gridStep_[3] = {1, 1, 1};  // mean edge spacing: the first guess of a lookup
    scalar tol_[3] = {0, 0, 0};       // bounds closer than this are one grid line

    // weights in CSR form: particle i owns entries [start_[i], start_[i+1])
    label nParticles_ = 0;
    label outside_ = 0;        // particles with no overlap on any process
    std::size_t revision_ = std::size_t(-1);
    labelList start_;
    DynamicList<label> cell_;
    DynamicList<scalar> weight_;
    List<scalar> diameter_;

    // Work buffers of the per-step operations, kept across steps so that a step allocates
    // (and the kernel zero-fills) no new memory: nParticles or nCells entries each.
    List<scalar> total_;               // update(): Σ_c w_ic before normalising
    mutable scalarField solid_;        // porosity(): deposited solid volume per cell
    bool solidReady_ = false;          // solid_ deposited by update() (updateGrid2D, serial)
    scalar solidVolumeParticles_ = 0;  // and Σ_i V_i with it
    mutable List<scalar> packed_;      // combineColumns(): interleaved columns
    DynamicList<label> cand_;          // update(): candidate cells of one particle
    // updateGrid2D(): the particles across one grid line, two entries each: the first of
    // their weight entries, the particle, the lines relative to the centre, the radius.
    DynamicList<label> faceEntry_, faceParticle_;
    DynamicList<scalar> faceLine_, faceRadius_;
    List<scalar> faceArea_;
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
