#include "kernelPorosity.H"

#include "wallPolyPatch.H"
#include "pcdd/errors.hpp"

namespace Foam
{
namespace pcddFoam
{

kernelPorosity::kernelPorosity
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    bool quasi2D,
    scalar slabThickness
)
:
    coeffs_(coeffs)
{
    ::pcdd::PorosityOptions opt;
    opt.dim = quasi2D ? 2 : 3;
    opt.slab_normal_axis = 2;
    opt.slab_thickness = quasi2D ? slabThickness : 0.0;
    if (!coeffs.found("h"))
    {
        FatalIOErrorInFunction(coeffs)
            << "entry 'h' (kernel smoothing length [m]) missing in "
            << coeffs.name() << " for 'porosity kernel'" << exit(FatalIOError);
    }
    opt.h = coeffs.get<scalar>("h");
    opt.kernel = coeffs.lookupOrDefault<word>("kernel", word(opt.kernel));
    opt.porosity_floor =
        coeffs.lookupOrDefault<scalar>("porosityFloor", opt.porosity_floor);

    const bool hasLambda = coeffs.found("lambda");
    const bool hasFill = coeffs.found("fillingRatio");
    if (hasLambda == hasFill)
    {
        FatalIOErrorInFunction(coeffs)
            << "give exactly one of 'lambda' or 'fillingRatio' in "
            << coeffs.name() << " for 'porosity kernel'" << exit(FatalIOError);
    }
    if (hasLambda) lambda_ = coeffs.get<scalar>("lambda");
    else
    {
        calibrate_ = true;
        fillingRatio_ = coeffs.get<scalar>("fillingRatio");
    }

    // Mirrors across every planar wall patch (normal pointing into the gas).
    const scalar tol = 1e-9*mesh.bounds().mag();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    for (const polyPatch& pp : patches)
    {
        if (!isA<wallPolyPatch>(pp)) continue;
        // Each distinct plane of the patch (a box column has several).
        DynamicList<vector> normals;
        DynamicList<point> points;
        forAll(pp, facei)
        {
            const vector n = -pp.faceNormals()[facei];  // into the domain
            const point& c = pp.faceCentres()[facei];
            bool known = false;
            forAll(normals, k)
            {
                if ((normals[k] & n) > 1 - 1e-10 && mag((c - points[k]) & n) < tol)
                {
                    known = true;
                    break;
                }
            }
            if (!known)
            {
                normals.append(n);
                points.append(c);
            }
        }
        // Gather planes over processors: every rank mirrors the same set.
        List<List<vector>> gn(Pstream::nProcs()), gp(Pstream::nProcs());
        gn[Pstream::myProcNo()] = normals;
        gp[Pstream::myProcNo()] = points;
        Pstream::gatherList(gn); Pstream::scatterList(gn);
        Pstream::gatherList(gp); Pstream::scatterList(gp);
        DynamicList<vector> allN;
        DynamicList<point> allP;
        forAll(gn, proc)
        {
            forAll(gn[proc], k)
            {
                const vector& n = gn[proc][k];
                const point& c = gp[proc][k];
                bool known = false;
                forAll(allN, m)
                {
                    if ((allN[m] & n) > 1 - 1e-10 && mag((c - allP[m]) & n) < tol)
                    {
                        known = true;
                        break;
                    }
                }
                if (known) continue;
                allN.append(n);
                allP.append(c);
                // In quasi-2D a wall parallel to the slab would be an empty patch.
                if (quasi2D && mag(n.z()) > 1e-10) continue;
                opt.planes.push_back
                (
                    {
                        ::pcdd::Vec3(c.x(), c.y(), c.z()),
                        ::pcdd::Vec3(n.x(), n.y(), n.z())
                    }
                );
            }
        }
        if (pp.size() && normals.size() > 6)
        {
            WarningInFunction
                << "wall patch " << pp.name() << " has " << normals.size()
                << " planes: curved walls are not mirrored exactly" << endl;
        }
    }

    try
    {
        estimator_.reset(new ::pcdd::KernelPorosityEstimator(opt));
    }
    catch (const ::pcdd::InvalidArgument& e)
    {
        FatalIOErrorInFunction(coeffs)
            << "kernel porosity settings in " << coeffs.name() << ": " << e.what()
            << exit(FatalIOError);
    }
    Info<< "pcddFoam: kernel porosity, " << opt.kernel.c_str() << " kernel, h = " << opt.h << " m, "
        << opt.planes.size() << " mirror planes"
        << (calibrate_ ? ", lambda calibrated to the filling ratio" : "") << endl;
}


void kernelPorosity::compute
(
    const ::pcdd::foam::ParticleSet& set,
    std::vector<double>& eps
)
{
    const std::size_t n = set.size();
    std::vector<double> xyz(3*n);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) xyz[3*i + k] = set.position[i][k];
    std::vector<double> sums;
    try
    {
        estimator_->solid_sums(xyz.data(), set.diameter.data(), n, n, sums);
        if (calibrate_)
        {
            double total = 0;
            for (const double s : sums) total += s;
            lambda_ = ::pcdd::calibrate_lambda(total, n, fillingRatio_);
        }
        const ::pcdd::PorosityResult r = estimator_->porosity_from_sums(sums, lambda_);
        eps = r.porosity;
        double mean = 0;
        for (const double e : eps) mean += e;
        Info<< "pcddFoam: kernel porosity lambda = " << lambda_
            << ", mean over particles " << (n ? mean/n : 1.0)
            << ", clamped to the floor: " << label(r.clamped) << " of " << label(n)
            << endl;
    }
    catch (const ::pcdd::InvalidArgument& e)
    {
        FatalIOErrorInFunction(coeffs_)
            << "kernel porosity (" << coeffs_.name() << "): " << e.what()
            << exit(FatalIOError);
    }
}

} // End namespace pcddFoam
} // End namespace Foam
