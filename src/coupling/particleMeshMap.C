#include "particleMeshMap.H"
#include "demDictionaries.H"


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::poroDem::particleMeshMap::mappingMethod>
Foam::poroDem::particleMeshMap::mappingMethodNames
({
    { mappingMethod::cellCentre, "cellCentre" },
    { mappingMethod::subParticle, "subParticle" },
    { mappingMethod::kernel, "kernel" },
});

const Foam::Enum<Foam::poroDem::particleMeshMap::forceModel>
Foam::poroDem::particleMeshMap::forceModelNames
({
    { forceModel::darcy, "darcy" },
    { forceModel::buoyancy, "buoyancy" },
    { forceModel::none, "none" },
});

const Foam::Enum<Foam::poroDem::particleMeshMap::interpolationMethod>
Foam::poroDem::particleMeshMap::interpolationMethodNames
({
    { interpolationMethod::cell, "cell" },
    { interpolationMethod::cellPoint, "cellPoint" },
    { interpolationMethod::faceGradient, "faceGradient" },
    { interpolationMethod::kernel, "kernel" },
});

const Foam::Enum<Foam::poroDem::particleMeshMap::depositMethod>
Foam::poroDem::particleMeshMap::depositMethodNames
({
    { depositMethod::cell, "cell" },
    { depositMethod::cellPoint, "cellPoint" },
});



// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::poroDem::particleMeshMap::settings
Foam::poroDem::particleMeshMap::read(const dictionary& dict)
{
    settings s;
    s.volume.method =
        mappingMethodNames.getOrDefault("mapping", dict, mappingMethod::kernel);
    s.force = forceModelNames.getOrDefault("particleForce", dict, forceModel::darcy);
    s.interpolation =
        interpolationMethodNames.getOrDefault
        (
            "pressureInterpolation", dict, interpolationMethod::cellPoint
        );

    if (s.volume.method == mappingMethod::subParticle)
    {
        const dictionary coeffs(dict.subOrEmptyDict("subParticleCoeffs"));
        demIO::checkEntries(coeffs, wordList({"shells", "pointsPerShell", "deposit"}));
        s.volume.deposit = depositMethodNames.getOrDefault("deposit", coeffs, depositMethod::cell);
        const label nShells = coeffs.getOrDefault<label>("shells", 4);
        const label nPerShell = coeffs.getOrDefault<label>("pointsPerShell", 16);
        if (nShells < 1 || nPerShell < 2 || nPerShell % 2 != 0)
        {
            FatalIOErrorInFunction(dict)
                << "subParticleCoeffs in " << dict.name() << ": shells ("
                << nShells << ") must be >= 1 and pointsPerShell ("
                << nPerShell << ") even and >= 2" << exit(FatalIOError);
        }
        s.volume.shells = nShells;
        s.volume.pointsPerShell = nPerShell;
    }
    if (s.volume.method == mappingMethod::kernel)
    {
        const dictionary coeffs(dict.subOrEmptyDict("kernelCoeffs"));
        demIO::checkEntries(coeffs, wordList({"support"}));
        s.volume.kernelSupport = coeffs.getOrDefault<scalar>("support", 2);
        if (!(s.volume.kernelSupport >= 1 && s.volume.kernelSupport <= 100))
        {
            FatalIOErrorInFunction(dict)
                << "kernelCoeffs.support in " << dict.name() << " must lie in"
                << " [1, 100] (support radius / cell size), not "
                << s.volume.kernelSupport << exit(FatalIOError);
        }
    }

    if
    (
        s.interpolation == interpolationMethod::kernel
     && s.volume.method != mappingMethod::kernel
    )
    {
        FatalIOErrorInFunction(dict)
            << "pressureInterpolation kernel in " << dict.name()
            << " is the adjoint of the kernel mapping: it needs mapping kernel, not "
            << mappingMethodNames[s.volume.method] << exit(FatalIOError);
    }
    if (s.force == forceModel::darcy)
    {
        const dictionary coeffs(dict.subOrEmptyDict("darcyCoeffs"));
        demIO::checkEntries(coeffs, wordList({"maxPorosity"}));
        s.maxPorosity = coeffs.getOrDefault<scalar>("maxPorosity", 0.9);
        if (!(s.maxPorosity >= 0 && s.maxPorosity < 1))
        {
            FatalIOErrorInFunction(dict)
                << "darcyCoeffs.maxPorosity in " << dict.name()
                << " must be in [0, 1), not " << s.maxPorosity
                << exit(FatalIOError);
        }
    }
    return s;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poroDem::particleMeshMap::particleMeshMap
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    settings_(read(dict)),
    locator_(mesh),
    volume_(mesh, locator_, settings_.volume),
    force_
    (
        mesh,
        locator_,
        settings_.force,
        settings_.interpolation,
        settings_.maxPorosity,
        &volume_.kernel()
    )
{
    Info<< "particleMeshMap: mapping " << mappingMethodNames[method()];
    if (method() == mappingMethod::subParticle)
    {
        Info<< " (" << unitSamples().size() << " samples per particle, deposit "
            << depositMethodNames[deposit()] << ")";
    }
    if (method() == mappingMethod::kernel)
    {
        Info<< " (Wendland C2, support " << kernelSupport() << " cell sizes)";
    }
    Info<< ", particleForce " << forceModelNames[particleForce()];
    if (particleForce() == forceModel::darcy)
    {
        Info<< " (maxPorosity " << maxPorosity() << ")";
    }
    Info<< ", pressureInterpolation "
        << interpolationMethodNames[pressureInterpolation()] << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::particleMeshMap::addParticleForces
(
    const volScalarField& p,
    const volScalarField& porosity,
    dem::Particles& particles
) const
{
    std::vector<dem::Vec3> F;
    fluidForces(p, porosity, particles, F);
    for (std::size_t i = 0; i < F.size(); ++i)
    {
        particles.force[i] += F[i];
    }
}


// ************************************************************************* //
