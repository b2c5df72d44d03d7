// The gas Courant number (OpenFOAM's incompressible CourantNo.H, with its line written on
// logged steps only: createLogControl.H).
scalar CoNum = 0.0;
scalar meanCoNum = 0.0;
{
    scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi))().primitiveField()
    );

    CoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();

    meanCoNum =
        0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
}
if (logStep)
{
    Info<< "Courant Number mean: " << meanCoNum
        << " max: " << CoNum << endl;
}
