// Start-up check of a coupled run (particleSource socket or inProcess): the gas step is the
// coupling interval and stays fixed (adjustTimeStep must be off), so nothing reduces it when
// the flow is fast. The gas Courant number of the initial field (inlet and wall values
// included) at that step is compared with the limit maxCourant (constant/pcddProperties,
// default 1); above it the run stops before the coupling starts, naming the Courant number,
// the limit and the largest safe deltaT.
//   Co = deltaT · max( ½ Σ_f |φ_f| / V_c  (OpenFOAM's CourantNo.H),
//                      max_f |φ_f| / V_c  (the cell next to face f) )
// The second term is the Courant number the cell has once the flux of its face passes through
// it (in and out): a still initial field behind a fast inlet gives only half of it in the
// first term.
{
    const scalar maxCourant = pcddProperties.lookupOrDefault<scalar>("maxCourant", 1.0);
    if (!(maxCourant > 0) || !std::isfinite(maxCourant))
    {
        FatalIOErrorInFunction(pcddProperties)
            << "entry 'maxCourant' in " << pcddProperties.name()
            << " must be a finite number > 0, got " << maxCourant << exit(FatalIOError);
    }
    const scalar dt = runTime.deltaTValue();
    const scalarField& V = mesh.V().field();
    const scalarField sumPhi(fvc::surfaceSum(mag(phi))().primitiveField());
    const scalar coCells = 0.5*gMax(sumPhi/V)*dt;
    scalar faceRate = 0;
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    forAll(nei, facei)
    {
        faceRate = max
        (
            faceRate,
            mag(phi[facei])/min(V[own[facei]], V[nei[facei]])
        );
    }
    forAll(phi.boundaryField(), patchi)
    {
        const fvsPatchScalarField& pphi = phi.boundaryField()[patchi];
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        forAll(pphi, facei)
        {
            faceRate = max(faceRate, mag(pphi[facei])/V[fc[facei]]);
        }
    }
    reduce(faceRate, maxOp<scalar>());
    const scalar courant = max(coCells, faceRate*dt);
    Info<< "pcddFoam: check Courant number at start: Co = " << courant
        << " (deltaT " << dt << " s, the coupling interval, fixed; cells "
        << coCells << ", largest face flux through its cell " << faceRate*dt
        << "); limit maxCourant = " << maxCourant << endl;
    if (courant > maxCourant)
    {
        FatalErrorInFunction
            << "the gas Courant number at the start, Co = " << courant
            << ", exceeds the limit maxCourant = " << maxCourant
            << " at the fixed coupled time step deltaT = " << dt
            << " s (the coupling interval: adjustTimeStep cannot reduce it);"
            << " the largest safe deltaT is " << dt*maxCourant/courant
            << " s (deltaT x maxCourant/Co): reduce deltaT in "
            << runTime.controlDict().name()
            << " (and the DEM step with it: a whole number of DEM steps per gas step),"
            << " or raise maxCourant in constant/pcddProperties"
            << exit(FatalError);
    }
}
