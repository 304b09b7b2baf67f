#include "particleFluidForce.H"
#include "demVectors.H"

#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "interpolationCellPoint.H"

#include "dem/SphereGeometry.hpp"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poroDem::particleFluidForce::particleFluidForce
(
    const fvMesh& mesh,
    const particleCellLocator& locator,
    const forceModel force,
    const interpolationMethod interpolation,
    const scalar maxPorosity,
    const solidVolumeKernel* kernel
)
:
    mesh_(mesh),
    locator_(locator),
    force_(force),
    interpolation_(interpolation),
    maxPorosity_(maxPorosity),
    kernel_(kernel)
{
    if (interpolation_ == interpolationMethod::kernel && !kernel_)
    {
        FatalErrorInFunction
            << "pressureInterpolation kernel without the mapping's kernel" << exit(FatalError);
    }
}


const Foam::poroDem::solidVolumeKernel&
Foam::poroDem::particleFluidForce::readyKernel() const
{
    if (!kernel_->ready())
    {
        FatalErrorInFunction
            << "pressureInterpolation kernel before the first solid-volume mapping"
            << exit(FatalError);
    }
    return *kernel_;
}


void Foam::poroDem::particleFluidForce::weighWithGradients
(
    const solidVolumeKernel& kernel,
    const bool kept,
    const dem::Particles& particles,
    const std::size_t i
) const
{
    // The candidates the mapping kept for ball i (the particles in the order
    // of its last deposit), or a scan (the same weights bit for bit)
    const point x = demIO::toVector(particles.x[i]);
    if (kept)
    {
        kernel.weighWithGradients(i, x, particles.radius[i], locator_.centreCell(i));
    }
    else
    {
        kernel.weighWithGradients(x, particles.radius[i], locator_.centreCell(i));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::particleFluidForce::particlePressure
(
    const volScalarField& p,
    const dem::Particles& particles,
    std::vector<double>& pp
) const
{
    locator_.locateAllCentres(particles);
    pp.resize(particles.size());

    if (interpolation_ == interpolationMethod::cell)
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const label celli = locator_.centreCell(i);
            pp[i] = celli < 0 ? 0 : p[celli];   // (-1: another rank's part of the mesh)
        }
        return;
    }
    if (interpolation_ == interpolationMethod::kernel)
    {
        const solidVolumeKernel& kernel = readyKernel();
        const bool kept = kernel.synced(particles.id);
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            weighWithGradients(kernel, kept, particles, i);
            scalar v = 0;
            forAll(kernel.cells(), k) v += kernel.weights()[k]*p[kernel.cells()[k]];
            pp[i] = v;
        }
        return;
    }

    const particleCellLocator::cellPointValues<scalar> interp(p);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        pp[i] = locator_.centreCell(i) < 0 ? 0 : locator_.interpolate(interp, i);
    }
}


void Foam::poroDem::particleFluidForce::fluidForces
(
    const volScalarField& p,
    const volScalarField& porosity,
    const dem::Particles& particles,
    std::vector<dem::Vec3>& F
) const
{
    // Only cell and cellPoint read grad(p) (kernel: the interpolant's own
    // gradient; faceGradient: snGrad)
    // (a parallel run: every rank, particles or not, for the collective
    // gradient and point interpolation)
    const bool needsGradient =
        force_ != forceModel::none && (!particles.empty() || locator_.partOfMesh())
     && (interpolation_ == interpolationMethod::cell || interpolation_ == interpolationMethod::cellPoint);
    if (!needsGradient)
    {
        forces(p, nullptr, porosity, particles, F);
        return;
    }
    const tmp<volVectorField> tgradP(fvc::grad(p));
    forces(p, &tgradP(), porosity, particles, F);
}


void Foam::poroDem::particleFluidForce::fluidForces
(
    const volScalarField& p,
    const volVectorField& gradP,
    const volScalarField& porosity,
    const dem::Particles& particles,
    std::vector<dem::Vec3>& F
) const
{
    forces(p, &gradP, porosity, particles, F);
}


void Foam::poroDem::particleFluidForce::forces
(
    const volScalarField& p,
    const volVectorField* gradP,
    const volScalarField& porosity,
    const dem::Particles& particles,
    std::vector<dem::Vec3>& F
) const
{
    F.assign(particles.size(), dem::Vec3::Zero());
    if (force_ == forceModel::none || (particles.empty() && !locator_.partOfMesh()))
    {
        return;
    }

    locator_.locateAllCentres(particles);

    if (interpolation_ == interpolationMethod::kernel)
    {
        kernelForces(p, porosity, particles, F);
        return;
    }

    autoPtr<particleCellLocator::cellPointValues<vector>> interp;
    tmp<surfaceScalarField> tsn;
    if (interpolation_ == interpolationMethod::cellPoint)
    {
        interp.reset(new particleCellLocator::cellPointValues<vector>(*gradP));
    }
    else if (interpolation_ == interpolationMethod::faceGradient)
    {
        tsn = fvc::snGrad(p);
    }

    const bool scaled = gradientScale_ != vector::one;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const label celli = locator_.centreCell(i);
        if (celli < 0) continue;    // another rank's part of the mesh
        const vector g =
            tsn.valid() ? faceGradient(tsn(), demIO::toVector(particles.x[i]), celli)
          : interp.valid() ? locator_.interpolate(interp(), i)
          : (*gradP)[celli];

        scalar factor = 1;
        if (force_ == forceModel::darcy)
        {
            // 1/(1-n) with n clamped to [0, maxPorosity]: never singular
            const scalar n = min(max(porosity[celli], 0.0), maxPorosity_);
            factor = 1/(1 - n);
        }

        const vector f =
            -dem::sphereVolume(particles.radius[i])*factor*(scaled ? vector(cmptMultiply(gradientScale_, g)) : g);
        F[i] = dem::Vec3(f.x(), f.y(), f.z());
    }
}


void Foam::poroDem::particleFluidForce::kernelForces
(
    const volScalarField& p,
    const volScalarField& porosity,
    const dem::Particles& particles,
    std::vector<dem::Vec3>& F
) const
{
    const solidVolumeKernel& kernel = readyKernel();
    const bool kept = kernel.synced(particles.id);
    const bool scaled = gradientScale_ != vector::one;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        weighWithGradients(kernel, kept, particles, i);
        const std::vector<label>& cells = kernel.cells();
        vector g = Zero;
        scalar n = 0;
        forAll(cells, k)
        {
            g += p[cells[k]]*kernel.gradients()[k];
            n += kernel.weights()[k]*porosity[cells[k]];
        }
        scalar factor = 1;
        if (force_ == forceModel::darcy)
        {
            factor = 1/(1 - min(max(n, 0.0), maxPorosity_));
        }
        const vector f =
            -dem::sphereVolume(particles.radius[i])*factor*(scaled ? vector(cmptMultiply(gradientScale_, g)) : g);
        F[i] = dem::Vec3(f.x(), f.y(), f.z());
    }
}


Foam::vector Foam::poroDem::particleFluidForce::faceGradient
(
    const surfaceScalarField& sn,
    const point& x,
    const label celli
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    // Distances below this fraction of the cell size count as on the face
    const scalar tiny = 1e-6*Foam::cbrt(mesh_.V()[celli]);

    symmTensor T(Zero);
    vector v(Zero);
    for (const label facei : mesh_.cells()[celli])
    {
        scalar g;
        if (facei < mesh_.nInternalFaces())
        {
            g = sn[facei];
        }
        else
        {
            const label patchi = patches.whichPatch(facei);
            const fvsPatchScalarField& snp = sn.boundaryField()[patchi];
            if (snp.empty()) continue;      // empty patches (2D)
            g = snp[facei - patches[patchi].start()];
        }
        const scalar magS = mag(Sf[facei]);
        const scalar w = 1/max(mag((x - Cf[facei]) & Sf[facei])/magS, tiny);
        T += (w/magS)*sqr(Sf[facei]);
        v += w*Sf[facei]*g;
    }
    return inv(T) & v;
}


Foam::vector Foam::poroDem::particleFluidForce::patchForce
(
    const volScalarField& p,
    const label patchi
)
{
    const fvMesh& mesh = p.mesh();
    if (patchi < 0 || patchi >= mesh.boundary().size())
    {
        FatalErrorInFunction
            << "No patch " << patchi << " in the mesh of " << p.name()
            << " (" << mesh.boundary().size() << " patches)" << exit(FatalError);
    }
    return gSum(p.boundaryField()[patchi]*mesh.Sf().boundaryField()[patchi]);
}


// ************************************************************************* //
