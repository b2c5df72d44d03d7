#include "particleMeshCoupling.H"

#include "boundBox.H"
#include "mathematicalConstants.H"
#include "pcdd/overlap.hpp"

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace pcddFoam
{

using constant::mathematical::pi;

particleMeshCoupling::particleMeshCoupling
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    Vcoupling_(mesh.V().field())
{
    const Vector<label>& solD = mesh.solutionD();
    cellBoxes();
    if (mesh.nSolutionD() == 3)
    {
        quasi2D_ = false;
        samples_ = dict.lookupOrDefault<label>("samplesPerDiameter", 6);
        if (samples_ < 2)
        {
            FatalIOErrorInFunction(dict)
                << "entry 'samplesPerDiameter' in " << dict.name()
                << " must be >= 2, got " << samples_ << exit(FatalIOError);
        }
    }
    else if (mesh.nSolutionD() == 2 && solD.z() == -1)
    {
        checkQuasi2DMesh(dict);
    }
    else
    {
        FatalErrorInFunction
            << "pcddFoam needs a 3D mesh or a quasi-2D mesh one cell thick in z"
            << " with empty front/back patches (solution directions "
            << solD << ")" << exit(FatalError);
    }
    buildBins();
    buildGrid();
}


void particleMeshCoupling::cellBoxes()
{
    const label nCells = mesh_.nCells();
    bbMin_.setSize(nCells);
    bbMax_.setSize(nCells);
    const pointField& pts = mesh_.points();
    const labelListList& cellPts = mesh_.cellPoints();
    boxCells_ = true;
    forAll(cellPts, c)
    {
        boundBox bb(pts, cellPts[c], false);
        bbMin_[c] = bb.min();
        bbMax_[c] = bb.max();
        const vector span = bb.span();
        if (mag(span.x()*span.y()*span.z() - mesh_.V()[c]) > 1e-8*mesh_.V()[c])
        {
            boxCells_ = false;
        }
    }
    reduce(boxCells_, andOp<bool>());
}


void particleMeshCoupling::checkQuasi2DMesh(const dictionary& dict)
{
    if (!dict.found("slabThickness"))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'slabThickness' missing in " << dict.name()
            << ": a quasi-2D mesh needs the slab thickness t [m] for the"
            << " porosity (doc/design.md §2: t = d_p)" << exit(FatalIOError);
    }
    slab_ = dict.get<scalar>("slabThickness");
    if (!(slab_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'slabThickness' in " << dict.name() << " must be > 0, got "
            << slab_ << exit(FatalIOError);
    }
    // The exact disc ∩ cell area needs every cell to be its x-y bounding box.
    if (!boxCells_)
    {
        FatalErrorInFunction
            << "the quasi-2D disc-cell overlap needs axis-aligned box cells"
            << " (a Cartesian, blockMesh-type mesh); this mesh has other cells"
            << exit(FatalError);
    }
    area_.setSize(mesh_.nCells());
    forAll(area_, c)
    {
        const vector span = bbMax_[c] - bbMin_[c];
        area_[c] = span.x()*span.y();
        Vcoupling_[c] = area_[c]*slab_;
    }
}


void particleMeshCoupling::buildBins()
{
    const label nCells = mesh_.nCells();
    if (nCells == 0) return;
    boundBox all(bbMin_, false);
    all.add(bbMax_);
    b0_ = all.min();
    const vector span = all.span();
    const int dims = quasi2D_ ? 2 : 3;
    // About one cell per bin.
    const scalar side = Foam::pow(gSum(mesh_.V())/returnReduce(nCells, sumOp<label>())
        /(quasi2D_ ? span.z() : 1.0), 1.0/dims);
    label total = 1;
    for (int k = 0; k < 3; ++k)
    {
        nb_[k] = k < dims ? max(1, min(label(span[k]/side) + 1, 1024)) : 1;
        bd_[k] = span[k]/nb_[k] + VSMALL;
        total *= nb_[k];
    }
    List<DynamicList<label>> bins(total);
    auto index = [&](scalar x, int k)
    {
        return max(label(0), min(nb_[k] - 1, label(std::floor((x - b0_[k])/bd_[k]))));
    };
    for (label c = 0; c < nCells; ++c)
    {
        for (label kz = index(bbMin_[c].z(), 2); kz <= index(bbMax_[c].z(), 2); ++kz)
        for (label jy = index(bbMin_[c].y(), 1); jy <= index(bbMax_[c].y(), 1); ++jy)
        for (label ix = index(bbMin_[c].x(), 0); ix <= index(bbMax_[c].x(), 0); ++ix)
            bins[(kz*nb_[1] + jy)*nb_[0] + ix].append(c);
    }
    bins_.setSize(total);
    forAll(bins, b) bins_[b].transfer(bins[b]);
}


void particleMeshCoupling::buildGrid()
{
    grid_ = false;
    gridCell_.clear();
    const label nCells = mesh_.nCells();
    if (!boxCells_ || nCells == 0) return;
    const int dims = quasi2D_ ? 2 : 3;
    label n[3] = {1, 1, 1};
    for (int k = 0; k < dims; ++k)
    {
        std::vector<scalar>& e = edges_[k];
        e.clear();
        e.reserve(2*nCells);
        for (label c = 0; c < nCells; ++c)
        {
            e.push_back(bbMin_[c][k]);
            e.push_back(bbMax_[c][k]);
        }
        std::sort(e.begin(), e.end());
        // One edge per grid line: blockMesh computes the points of a line one by one, and
        // they can differ in the last bits (the riser's 10 x 160 mesh, written with 17 digits,
        // has 24 distinct x and 267 distinct y values for its 11 and 161 lines), so values
        // closer than tol (1e-9 of the extent) are one edge, the
        // first of them. A cell then spans its interval to within tol: the lookups below
        // compare with the edges, the overlap geometry uses the cells' own boxes, and what a
        // candidate test can decide differently at that scale is a sliver of ~1e-9 of a cell.
        tol_[k] = 1e-9*(e.back() - e.front());
        std::size_t kept = 0;
        for (std::size_t j = 0; j < e.size(); ++j)
        {
            if (kept == 0 || e[j] - e[kept - 1] > tol_[k]) e[kept++] = e[j];
        }
        e.resize(kept);
        n[k] = label(e.size()) - 1;
        if (n[k] < 1) return;
    }
    // As many slots as cells, and each cell on its own slot: every slot holds one cell.
    if (n[0]*n[1]*n[2] != nCells) return;
    labelList slotCell(nCells, -1);
    for (label c = 0; c < nCells; ++c)
    {
        label slot = 0;
        for (int k = dims - 1; k >= 0; --k)
        {
            const std::vector<scalar>& e = edges_[k];
            const label i = label
            (
                std::lower_bound(e.begin(), e.end(), bbMin_[c][k] - tol_[k]) - e.begin()
            );
            // The cell must span one grid interval (its bounds on the edges to within tol).
            if
            (
                i >= n[k]
             || std::abs(e[i] - bbMin_[c][k]) > tol_[k]
             || std::abs(e[i + 1] - bbMax_[c][k]) > tol_[k]
            )
            {
                return;
            }
            slot = slot*n[k] + i;
        }
        if (slotCell[slot] != -1) return;
        slotCell[slot] = c;
    }
    gridCell_.transfer(slotCell);
    for (int k = 0; k < dims; ++k)
    {
        gridStep_[k] = (edges_[k].back() - edges_[k].front())/n[k];
    }
    // blockMesh numbers the cells of a block x fastest, as the slots: then a box's slots in
    // slot order are its cells in ascending order, and need no sort.
    gridAscending_ = true;
    for (label slot = 1; slot < gridCell_.size(); ++slot)
    {
        gridAscending_ = gridAscending_ && gridCell_[slot - 1] < gridCell_[slot];
    }
    grid_ = true;
}


bool particleMeshCoupling::gridRanges
(
    const point& lo,
    const point& hi,
    label i0[3],
    label i1[3],
    label n[3]
) const
{
    const int dims = quasi2D_ ? 2 : 3;
    // A non-finite box finds nothing (as the bins' index arithmetic does).
    for (int k = 0; k < dims; ++k)
    {
        if (!std::isfinite(lo[k]) || !std::isfinite(hi[k])) return false;
    }
    // Slot i overlaps in direction k iff edge[i + 1] > lo and edge[i] < hi: the same
    // comparisons as the bins' box test (candidateCells), on the same numbers. With
    // below = #{edges <= lo} and under = #{edges < hi} that is i in
    // [below − 1, under − 1]. The counts start from a guess for evenly spaced edges and
    // are corrected by exact comparisons (a binary search costs more here: its
    // branches mispredict).
    for (int k = 0; k < 3; ++k)
    {
        i0[k] = 0;
        i1[k] = 0;
        n[k] = 1;
    }
    for (int k = 0; k < dims; ++k)
    {
        const std::vector<scalar>& e = edges_[k];
        const label ne = label(e.size());
        n[k] = ne - 1;
        const auto guess = [&](scalar x)
        {
            const scalar g = (x - e[0])/gridStep_[k];
            return g < 0 ? label(0) : g >= n[k] ? ne : label(g) + 1;
        };
        label below = guess(lo[k]);
        while (below > 0 && !(e[below - 1] <= lo[k])) --below;
        while (below < ne && e[below] <= lo[k]) ++below;
        label under = guess(hi[k]);
        while (under > 0 && !(e[under - 1] < hi[k])) --under;
        while (under < ne && e[under] < hi[k]) ++under;
        i0[k] = max(label(0), below - 1);
        i1[k] = min(n[k] - 1, under - 1);
        if (i0[k] > i1[k]) return false;
    }
    return true;
}


void particleMeshCoupling::candidateCells
(
    const point& lo,
    const point& hi,
    DynamicList<label>& cells
) const
{
    cells.clear();
    if (bins_.empty()) return;
    const int dims = quasi2D_ ? 2 : 3;
    if (grid_)
    {
        label i0[3], i1[3], n[3];
        if (!gridRanges(lo, hi, i0, i1, n)) return;
        for (label kz = i0[2]; kz <= i1[2]; ++kz)
        for (label jy = i0[1]; jy <= i1[1]; ++jy)
        for (label ix = i0[0]; ix <= i1[0]; ++ix)
            cells.append(gridCell_[(kz*n[1] + jy)*n[0] + ix]);
        if (gridAscending_) return;
        // Ascending, as the bins give them (cell numbering need not follow the slots). An
        // insertion sort: a particle's few cells cost a comparison or two each instead of
        // std::sort's call (the same order: labels are distinct).
        for (label a = 1; a < cells.size(); ++a)
        {
            const label c = cells[a];
            label b = a;
            for (; b > 0 && cells[b - 1] > c; --b) cells[b] = cells[b - 1];
            cells[b] = c;
        }
        return;
    }
    label i0[3], i1[3];
    for (int k = 0; k < 3; ++k)
    {
        if (k >= dims) { i0[k] = 0; i1[k] = 0; continue; }
        i0[k] = label(std::floor((lo[k] - b0_[k])/bd_[k]));
        i1[k] = label(std::floor((hi[k] - b0_[k])/bd_[k]));
        if (i1[k] < 0 || i0[k] >= nb_[k]) return;  // outside the local mesh
        i0[k] = max(label(0), i0[k]);
        i1[k] = min(nb_[k] - 1, i1[k]);
    }
    for (label kz = i0[2]; kz <= i1[2]; ++kz)
    for (label jy = i0[1]; jy <= i1[1]; ++jy)
    for (label ix = i0[0]; ix <= i1[0]; ++ix)
        for (const label c : bins_[(kz*nb_[1] + jy)*nb_[0] + ix])
        {
            bool overlap = true;
            for (int k = 0; k < dims; ++k)
            {
                overlap = overlap && bbMax_[c][k] > lo[k] && bbMin_[c][k] < hi[k];
            }
            if (overlap) cells.append(c);
        }
    // A cell spanning several bins is found several times.
    std::sort(cells.begin(), cells.end());
    cells.resize(label(std::unique(cells.begin(), cells.end()) - cells.begin()));
}


label particleMeshCoupling::gridCellHolding
(
    const point& lo,
    const point& hi
) const
{
    if (!grid_) return -1;
    const int dims = quasi2D_ ? 2 : 3;
    label idx[3] = {0, 0, 0}, n[3] = {1, 1, 1};
    for (int k = 0; k < dims; ++k)
    {
        const std::vector<scalar>& e = edges_[k];
        n[k] = label(e.size()) - 1;
        // The slot from evenly spaced edges, then the exact test against its own edges: the
        // box lies in [e_i, e_i+1], so no other slot passes candidateCells' overlap test
        // (e_j+1 > lo and e_j < hi). Anything else (an edge nearer than the guess, the box
        // across an edge or outside the mesh, a non-finite position) is left to candidateCells.
        const scalar g = (lo[k] - e[0])/gridStep_[k];
        if (!(g >= 0 && g < scalar(n[k]))) return -1;
        const label i = label(g);
        if (!(e[i] <= lo[k] && hi[k] <= e[i + 1])) return -1;
        idx[k] = i;
    }
    return gridCell_[(idx[2]*n[1] + idx[1])*n[0] + idx[0]];
}


label particleMeshCoupling::containingCell
(
    const point& p,
    const DynamicList<label>& cand
) const
{
    for (const label c : cand)
    {
        if (boxCells_)
        {
            // Half-open boxes: a point on a shared face belongs to one cell.
            if
            (
                p.x() >= bbMin_[c].x() && p.x() < bbMax_[c].x()
             && p.y() >= bbMin_[c].y() && p.y() < bbMax_[c].y()
             && p.z() >= bbMin_[c].z() && p.z() < bbMax_[c].z()
            )
            {
                return c;
            }
        }
        else if (mesh_.pointInCell(p, c))
        {
            return c;
        }
    }
    return -1;
}


void particleMeshCoupling::update(const ::pcdd::foam::ParticleSet& particles)
{
    if (particles.revision == revision_ && label(particles.size()) == nParticles_)
    {
        return;
    }
    revision_ = particles.revision;
    nParticles_ = label(particles.size());
    diameter_.setSize(nParticles_);
    start_.setSize(nParticles_ + 1);
    cell_.clear();
    weight_.clear();

    // Serial and not distributed, a particle's total is final as soon as its own cells are
    // done: normalised there and then (the same sums and divisions as the passes below).
    const bool local = !dist_ && !Pstream::parRun();
    List<scalar>& total = total_;
    total.setSize(nParticles_);
    outside_ = 0;

    solidReady_ = false;
    if (quasi2D_ && grid_ && gridAscending_)
    {
        updateGrid2D(particles, local, true);
    }
    else
    {
        updateGeneral(particles, local);
    }
    start_[nParticles_] = cell_.size();
    if (local) return;

    // Normalise with the global total so that Σ_c w_ic = 1 over all processes.
    combine(total.begin(), nParticles_, 1);
    for (label i = 0; i < nParticles_; ++i)
        for (label e = start_[i]; e < start_[i + 1]; ++e)
            weight_[e] /= total[i];
    forAll(total, i)
    {
        if (!(total[i] > 0) && (!dist_ || dist_->primary(i))) ++outside_;
    }
    if (dist_) reduce(outside_, sumOp<label>());
}


void particleMeshCoupling::updateGrid2D
(
    const ::pcdd::foam::ParticleSet& particles,
    const bool local,
    const bool faceBatch
)
{
    // The quasi-2D grid (the riser): the numbers of updateGeneral's grid path, in one lean
    // loop. Per direction the two counts below = #{edges <= lo} and under = #{edges < hi}
    // (gridRanges' counts, from one guess and exact comparisons) give both the slots
    // [below − 1, under − 1] the particle's box overlaps and whether it lies inside one cell
    // (below == under, inside the grid: gridCellHolding's test e_i <= lo, hi <= e_i+1, also
    // where gridCellHolding's guess is off, whose fallback gave the same weight 1 = a/a).
    // The CSR entries are written through pointers into storage kept across steps.
    // Serial (local): each particle's weights are normalised as soon as its cells are done,
    // and the solid volumes deposited for porosity() after the loop, particle by particle (the
    // numbers, and each cell's order of sums, of porosity()'s own pass, which then only
    // converts).
    // A particle that crosses one grid line only (most of the others: 88 % for 54 µm particles
    // spread uniformly over 250 µm cells, the riser's) gets
    // its two areas after the loop, all such particles at once on vector lanes
    // (pcdd::disc_half_plane_areas: the area on the line's low side; the other is π r² minus
    // it). If one of them is not positive (a sliver: the line within rounding of the disc's
    // edge, which the general path drops), the whole update is redone without the batch.
    const label n = nParticles_;
    const scalar* const ex = edges_[0].data();
    const scalar* const ey = edges_[1].data();
    const label nex = label(edges_[0].size()), ney = label(edges_[1].size());
    const label nx = nex - 1, ny = ney - 1;
    const scalar invX = 1.0/gridStep_[0], invY = 1.0/gridStep_[1];
    const label* const slotCell = gridCell_.begin();
    const point* const bmin = bbMin_.begin();
    const point* const bmax = bbMax_.begin();
    scalar* const total = total_.begin();
    scalar* const diam = diameter_.begin();
    label* const start = start_.begin();
    scalarField& solid = solid_;
    scalar* solidc = nullptr;
    if (local)
    {
        solid.setSize(mesh_.nCells());
        solid = 0.0;
        solidc = solid.begin();
        solidVolumeParticles_ = 0;
    }

    // #{e <= x} (strict: #{e < x}) for sorted edges, from a guess corrected by comparisons
    // (a binary search's branches mispredict); x finite.
    const auto countBelow = [](const scalar* e, label ne, scalar x, label guess, bool strict)
    {
        label b = guess;
        if (strict)
        {
            while (b > 0 && !(e[b - 1] < x)) --b;
            while (b < ne && e[b] < x) ++b;
        }
        else
        {
            while (b > 0 && !(e[b - 1] <= x)) --b;
            while (b < ne && e[b] <= x) ++b;
        }
        return b;
    };
    const auto guessOf = [](const scalar* e, label nk, label ne, scalar x, scalar inv)
    {
        const scalar g = (x - e[0])*inv;
        return g < 0 ? label(0) : g >= nk ? ne : label(g) + 1;
    };

    label e = 0;
    label cap = min(cell_.capacity(), weight_.capacity());  // room for both
    label* cp = cell_.begin();
    scalar* wp = weight_.begin();
    const auto room = [&](label m)
    {
        if (e + m <= cap) return;
        cell_.setSize(e);
        weight_.setSize(e);
        cell_.reserve(2*(e + m));
        weight_.reserve(2*(e + m));
        cap = min(cell_.capacity(), weight_.capacity());
        cp = cell_.begin();
        wp = weight_.begin();
    };
    faceEntry_.clear();
    faceParticle_.clear();
    faceLine_.clear();
    faceRadius_.clear();
    for (label i = 0; i < n; ++i)
    {
        start[i] = e;
        const scalar px = particles.position[i][0], py = particles.position[i][1];
        const scalar d = particles.diameter[i];
        const scalar r = 0.5*d;
        diam[i] = d;
        const scalar lox = px - r, hix = px + r, loy = py - r, hiy = py + r;
        // Most particles (61 % on the riser) lie inside the cell of their guessed slot: two
        // comparisons per direction find it (gridCellHolding's test); any other (a guess off
        // by rounding, a particle across a face, outside the grid, non-finite) is counted below.
        const scalar gx = (lox - ex[0])*invX, gy = (loy - ey[0])*invY;
        if (gx >= 0 && gx < nx && gy >= 0 && gy < ny)
        {
            const label sx = label(gx), sy = label(gy);
            if (ex[sx] <= lox && hix <= ex[sx + 1] && ey[sy] <= loy && hiy <= ey[sy + 1])
            {
                room(1);
                cp[e] = slotCell[sy*nx + sx];
                wp[e] = 1.0;
                ++e;
                total[i] = 1.0;
                continue;
            }
        }
        scalar t = 0.0;
        if
        (
            std::isfinite(lox) && std::isfinite(hix)
         && std::isfinite(loy) && std::isfinite(hiy)
        )
        {
            const label bx = countBelow(ex, nex, lox, guessOf(ex, nx, nex, lox, invX), false);
            const label ux = countBelow(ex, nex, hix, bx, true);
            const label by = countBelow(ey, ney, loy, guessOf(ey, ny, ney, loy, invY), false);
            const label uy = countBelow(ey, ney, hiy, by, true);
            if (bx == ux && by == uy && bx >= 1 && bx <= nx && by >= 1 && by <= ny)
            {
                // Inside one cell after all (the guess was off): weight exactly 1 (a/a).
                room(1);
                cp[e] = slotCell[(by - 1)*nx + bx - 1];
                wp[e] = 1.0;
                ++e;
                total[i] = 1.0;
                continue;
            }
            // Across one line (x: two cells of a row; y: two of a column), spanning both cells
            // in the other direction: the slab case of the overlap (DiscOverlap), whose two
            // half-plane terms off the disc are exactly 0 and π r².
            const bool acrossX = ux == bx + 1 && by == uy;
            const bool acrossY = uy == by + 1 && bx == ux;
            if
            (
                faceBatch && (acrossX || acrossY)
             && bx >= 1 && by >= 1 && ux <= nx && uy <= ny
            )
            {
                const label c0 = slotCell[(by - 1)*nx + bx - 1];
                const label c1 = acrossX ? slotCell[(by - 1)*nx + bx] : slotCell[by*nx + bx - 1];
                const int k = acrossX ? 0 : 1, o = 1 - k;  // across, along
                const scalar pk = k == 0 ? px : py, po = k == 0 ? py : px;
                if
                (
                    bmin[c0][o] - po <= -r && bmax[c0][o] - po >= r
                 && bmin[c1][o] - po <= -r && bmax[c1][o] - po >= r
                 && bmin[c0][k] - pk <= -r && bmax[c1][k] - pk >= r
                )
                {
                    room(2);
                    cp[e] = c0;
                    cp[e + 1] = c1;
                    faceEntry_.append(e);
                    faceParticle_.append(i);
                    faceLine_.append(bmax[c0][k] - pk);  // the low cell's area: half(a)
                    faceLine_.append(bmin[c1][k] - pk);  // the high one's: π r² − half(a)
                    faceRadius_.append(r);
                    faceRadius_.append(r);
                    e += 2;
                    continue;
                }
            }
            const label i0 = max(label(0), bx - 1), i1 = min(nx - 1, ux - 1);
            const label j0 = max(label(0), by - 1), j1 = min(ny - 1, uy - 1);
            if (i0 <= i1 && j0 <= j1)
            {
                room((i1 - i0 + 1)*(j1 - j0 + 1));
                ::pcdd::DiscOverlap disc(px, py, r);
                for (label jy = j0; jy <= j1; ++jy)
                for (label ix = i0; ix <= i1; ++ix)
                {
                    const label c = slotCell[jy*nx + ix];
                    const scalar a = disc.area(bmin[c].x(), bmax[c].x(), bmin[c].y(), bmax[c].y());
                    if (a > 0)
                    {
                        cp[e] = c;
                        wp[e] = a;
                        ++e;
                    }
                }
            }
        }
        for (label k = start[i]; k < e; ++k) t += wp[k];
        total[i] = t;
        if (local)
        {
            for (label k = start[i]; k < e; ++k) wp[k] /= t;
            if (!(t > 0)) ++outside_;
        }
    }
    start[n] = e;

    // The particles across one line: both half-plane terms of all at once.
    const label nFace = faceEntry_.size();
    faceArea_.setSize(2*nFace);
    ::pcdd::disc_half_plane_areas
    (
        std::size_t(2*nFace), faceLine_.cdata(), faceRadius_.cdata(), faceArea_.data()
    );
    for (label f = 0; f < nFace; ++f)
    {
        const label k = faceEntry_[f];
        const scalar r = faceRadius_[2*f];
        const scalar low = faceArea_[2*f];
        const scalar high = max(constant::mathematical::pi*r*r - faceArea_[2*f + 1], 0.0);
        if (!(low > 0 && high > 0))
        {
            // A sliver: the general path for all (the serial path's count of particles
            // outside the mesh starts again with it).
            if (local) outside_ = 0;
            updateGrid2D(particles, local, false);
            return;
        }
        const scalar t = 0.0 + low + high;
        wp[k] = local ? low/t : low;
        wp[k + 1] = local ? high/t : high;
        // Its particle: the one whose entries start at k.
        total[faceParticle_[f]] = t;
    }

    if (local)
    {
        // The solid volumes, particle by particle in order (porosity()'s sums).
        for (label i = 0; i < n; ++i)
        {
            const scalar Vp = particleVolume(diam[i]);
            for (label k = start[i]; k < start[i + 1]; ++k) solidc[cp[k]] += wp[k]*Vp;
            solidVolumeParticles_ += Vp;
        }
    }
    cell_.setSize(e);
    weight_.setSize(e);
    solidReady_ = local;
}


void particleMeshCoupling::updateGeneral
(
    const ::pcdd::foam::ParticleSet& particles,
    const bool local
)
{
    List<scalar>& total = total_;
    DynamicList<label>& cand = cand_;
    for (label i = 0; i < nParticles_; ++i)
    {
        start_[i] = cell_.size();
        const point x(particles.position[i][0], particles.position[i][1],
                      particles.position[i][2]);
        const scalar d = particles.diameter[i];
        const scalar r = 0.5*d;
        diameter_[i] = d;
        // Most particles of a fine-particle case lie inside one cell (54 µm in 250 µm cells:
        // 61 %): their one weight is exactly 1 (a/a of the overlap area, or of the sample
        // count), found without the geometry.
        const label inside = gridCellHolding(x - vector(r, r, r), x + vector(r, r, r));
        if (inside >= 0)
        {
            cell_.append(inside);
            weight_.append(1.0);
            total[i] = 1.0;  // 0 + 1: the sum below for its one weight
            continue;
        }
        // (The quasi-2D grid with ascending labels is updateGrid2D's.)
        candidateCells(x - vector(r, r, r), x + vector(r, r, r), cand);
        if (quasi2D_ && cand.size())
        {
            // One disc against its candidate cells: the areas of disc_rectangle_overlap_area,
            // the terms of shared faces and corners computed once.
            ::pcdd::DiscOverlap disc(x.x(), x.y(), r);
            for (const label c : cand)
            {
                const scalar a = disc.area
                (
                    bbMin_[c].x(), bbMax_[c].x(), bbMin_[c].y(), bbMax_[c].y()
                );
                if (a > 0)
                {
                    cell_.append(c);
                    weight_.append(a);
                }
            }
        }
        else if (!quasi2D_ && cand.size())
        {
            // Regular samples inside the sphere, counted per cell.
            const label n = samples_;
            const label first = cell_.size();
            for (label a = 0; a < n; ++a)
            for (label b = 0; b < n; ++b)
            for (label k = 0; k < n; ++k)
            {
                const vector off
                (
                    ((a + 0.5)/n - 0.5)*d,
                    ((b + 0.5)/n - 0.5)*d,
                    ((k + 0.5)/n - 0.5)*d
                );
                if (magSqr(off) > r*r) continue;
                const label c = containingCell(x + off, cand);
                if (c < 0) continue;
                label e = first;
                while (e < cell_.size() && cell_[e] != c) ++e;
                if (e == cell_.size())
                {
                    cell_.append(c);
                    weight_.append(1.0);
                }
                else
                {
                    weight_[e] += 1.0;
                }
            }
        }
        scalar t = 0.0;
        for (label e = start_[i]; e < cell_.size(); ++e) t += weight_[e];
        total[i] = t;
        if (local)
        {
            for (label e = start_[i]; e < cell_.size(); ++e) weight_[e] /= t;
            if (!(t > 0)) ++outside_;
        }
    }
}


void particleMeshCoupling::combine(scalar* values, label n, int width) const
{
    if (dist_)
    {
        dist_->combine(values, std::size_t(n), width);
        return;
    }
    // Replicated: every process holds every particle; sum the processes' shares.
    if (!Pstream::parRun()) return;
    List<scalar> all(n*width);
    for (label j = 0; j < n*width; ++j) all[j] = values[j];
    Pstream::listCombineGather(all, plusEqOp<scalar>());
    Pstream::listCombineScatter(all);
    for (label j = 0; j < n*width; ++j) values[j] = all[j];
}


scalar particleMeshCoupling::particleVolume(scalar d) const
{
    return quasi2D_ ? 0.25*pi*d*d*slab_ : pi*d*d*d/6.0;
}


particleMeshCoupling::porosityStats particleMeshCoupling::porosity
(
    volScalarField& alpha,
    volScalarField* alpha2D,
    scalar alphaMin
) const
{
    porosityStats stats;
    scalarField& solid = solid_;
    if (solidReady_)
    {
        // Deposited by update() (updateGrid2D, serial) with the same numbers as below.
        stats.solidVolumeParticles = solidVolumeParticles_;
    }
    else
    {
        solid.setSize(mesh_.nCells());
        solid = 0.0;
        // One pass: each particle's volume deposited and summed (the numbers of a deposit of
        // the volumes followed by their sum, in the same order).
        for (label i = 0; i < nParticles_; ++i)
        {
            const scalar Vp = particleVolume(diameter_[i]);
            for (label e = start_[i]; e < start_[i + 1]; ++e)
                solid[cell_[e]] += weight_[e]*Vp;
            if (!dist_ || dist_->primary(i)) stats.solidVolumeParticles += Vp;
        }
        if (dist_) reduce(stats.solidVolumeParticles, sumOp<scalar>());
    }

    scalarField& a = alpha.primitiveFieldRef();
    // Taken once: primitiveFieldRef() also marks the field changed and stores old times.
    scalarField* const a2D = alpha2D ? &alpha2D->primitiveFieldRef() : nullptr;
    forAll(a, c)
    {
        // 2D: area porosity (solid volume / (A_c t)); 3D: volume porosity.
        const scalar raw = 1.0 - solid[c]/Vcoupling_[c];
        stats.solidVolumeCells += solid[c];
        scalar eps = raw;
        if (quasi2D_)
        {
            if (a2D) (*a2D)[c] = raw;
            // A cell without solid (raw exactly 1) maps to exactly 1 (1 − k·0^1.5): its pow
            // is skipped.
            eps = raw == 1.0 ? 1.0 : raw > 0 ? ::pcdd::porosity_2d_to_3d(min(raw, 1.0)) : 0.0;
        }
        if (eps < alphaMin)
        {
            eps = alphaMin;
            ++stats.clampedCells;
        }
        a[c] = eps;
    }
    alpha.correctBoundaryConditions();
    if (alpha2D) alpha2D->correctBoundaryConditions();
    reduce(stats.clampedCells, sumOp<label>());
    reduce(stats.solidVolumeCells, sumOp<scalar>());
    stats.particlesOutside = outside_;
    return stats;
}


// Into out (resized, its storage reused when large enough): Σ_c w_ic f_c per particle.
template<class Type>
static void localAverage
(
    const labelList& start,
    const DynamicList<label>& cell,
    const DynamicList<scalar>& weight,
    label n,
    const Field<Type>& f,
    List<Type>& out
)
{
    out.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        Type s(Zero);
        for (label e = start[i]; e < start[i + 1]; ++e)
            s += weight[e]*f[cell[e]];
        out[i] = s;
    }
}


List<scalar> particleMeshCoupling::average(const volScalarField& f) const
{
    List<scalar> out;
    localAverage(start_, cell_, weight_, nParticles_, f.primitiveField(), out);
    combine(out.begin(), nParticles_, 1);
    return out;
}


List<vector> particleMeshCoupling::average(const volVectorField& f) const
{
    List<vector> out;
    localAverage(start_, cell_, weight_, nParticles_, f.primitiveField(), out);
    // A vector is 3 contiguous scalars (VectorSpace): the list is 3n scalars.
    combine(reinterpret_cast<scalar*>(out.begin()), nParticles_, 3);
    return out;
}


void particleMeshCoupling::combineColumns
(
    const List<std::pair<scalar*, int>>& columns
) const
{
    // Serial and replicated: combine() does nothing, so neither does the packing.
    if (!dist_ && !Pstream::parRun()) return;
    int width = 0;
    for (const auto& c : columns) width += c.second;
    List<scalar>& packed = packed_;
    packed.setSize(nParticles_*width);
    for (label i = 0; i < nParticles_; ++i)
    {
        label k = i*width;
        for (const auto& c : columns)
            for (int j = 0; j < c.second; ++j)
                packed[k++] = c.first[i*c.second + j];
    }
    combine(packed.begin(), nParticles_, width);
    for (label i = 0; i < nParticles_; ++i)
    {
        label k = i*width;
        for (const auto& c : columns)
            for (int j = 0; j < c.second; ++j)
                c.first[i*c.second + j] = packed[k++];
    }
}


void particleMeshCoupling::average
(
    const volVectorField& u, List<vector>& ui,
    const volScalarField& a, List<scalar>& ai,
    const volScalarField& b, List<scalar>& bi
) const
{
    // One pass over the weights for the three fields; each sum in the order of
    // localAverage (the same numbers as three separate passes).
    const vectorField& uc = u.primitiveField();
    const scalarField& ac = a.primitiveField();
    const scalarField& bc = b.primitiveField();
    ui.setSize(nParticles_);
    ai.setSize(nParticles_);
    bi.setSize(nParticles_);
    for (label i = 0; i < nParticles_; ++i)
    {
        vector su(Zero);
        scalar sa = 0, sb = 0;
        for (label e = start_[i]; e < start_[i + 1]; ++e)
        {
            const scalar w = weight_[e];
            const label c = cell_[e];
            su += w*uc[c];
            sa += w*ac[c];
            sb += w*bc[c];
        }
        ui[i] = su;
        ai[i] = sa;
        bi[i] = sb;
    }
    combineColumns
    ({
        {reinterpret_cast<scalar*>(ui.begin()), 3},
        {ai.begin(), 1},
        {bi.begin(), 1}
    });
}


template<class Type>
void particleMeshCoupling::averageWithVelocity
(
    const volVectorField& u, List<vector>& ui,
    const GeometricField<Type, fvPatchField, volMesh>& b, List<Type>& bi
) const
{
    // One pass for both fields, each sum in localAverage's order.
    const vectorField& uc = u.primitiveField();
    const Field<Type>& bc = b.primitiveField();
    ui.setSize(nParticles_);
    bi.setSize(nParticles_);
    for (label i = 0; i < nParticles_; ++i)
    {
        vector su(Zero);
        Type sb(Zero);
        for (label e = start_[i]; e < start_[i + 1]; ++e)
        {
            const scalar w = weight_[e];
            const label c = cell_[e];
            su += w*uc[c];
            sb += w*bc[c];
        }
        ui[i] = su;
        bi[i] = sb;
    }
    combineColumns
    ({
        {reinterpret_cast<scalar*>(ui.begin()), 3},
        {reinterpret_cast<scalar*>(bi.begin()), pTraits<Type>::nComponents}
    });
}


void particleMeshCoupling::average
(
    const volVectorField& u, List<vector>& ui,
    const volVectorField& g, List<vector>& gi
) const
{
    averageWithVelocity(u, ui, g, gi);
}


void particleMeshCoupling::average
(
    const volVectorField& u, List<vector>& ui,
    const volScalarField& b, List<scalar>& bi
) const
{
    averageWithVelocity(u, ui, b, bi);
}


void particleMeshCoupling::deposit(const UList<scalar>& q, scalarField& cells) const
{
    for (label i = 0; i < nParticles_; ++i)
        for (label e = start_[i]; e < start_[i + 1]; ++e)
            cells[cell_[e]] += weight_[e]*q[i];
}


void particleMeshCoupling::deposit(const UList<vector>& q, vectorField& cells) const
{
    for (label i = 0; i < nParticles_; ++i)
        for (label e = start_[i]; e < start_[i + 1]; ++e)
            cells[cell_[e]] += weight_[e]*q[i];
}


void particleMeshCoupling::deposit
(
    const UList<scalar>& q, scalarField& cells,
    const UList<vector>& qv, vectorField& cellsV
) const
{
    // One pass over the weights; each cell's sums in the order of the separate deposits.
    for (label i = 0; i < nParticles_; ++i)
        for (label e = start_[i]; e < start_[i + 1]; ++e)
        {
            const scalar w = weight_[e];
            const label c = cell_[e];
            cells[c] += w*q[i];
            cellsV[c] += w*qv[i];
        }
}

} // End namespace pcddFoam
} // End namespace Foam
