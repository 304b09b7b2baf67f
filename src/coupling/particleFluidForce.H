/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::particleFluidForce

Description
    Mesh -> particles and walls part of particleMeshMap: p at the particle
    centres, and the fluid force on each particle, a force model times an
    interpolation of grad(p):

        darcy     F = -V_p grad(p)/(1 - n)  (default; buoyancy + drag: the
                  total force of the water on the solid in the Darcy regime)
        buoyancy  F = -V_p grad(p)
        none      no force

    grad(p) = fvc::grad(p) (system/fvSchemes `grad(p)`), p and grad(p)
    taken at the centre by `pressureInterpolation cellPoint` (default,
    continuous across faces) or `cell` (the value of the centre's cell);
    or `faceGradient`: grad(p) from the compact face-normal gradients
    snGrad(p) of the centre's cell, weighted by 1/(distance to each face's
    plane) (linear between opposite faces of a hex, the face's own snGrad
    on the face), so that the force sees the odd-even pressure mode that
    fvc::grad misses and matches the Darcy fluxes (p itself is then
    interpolated cellPoint); or `kernel` (mapping kernel only): p and
    grad(p) of the kernel interpolant p(x) = sum_c w_c(x) p_c with the
    mapping's own weights, whose exact gradient sum_c p_c grad w_c makes
    the force the adjoint of the solid-volume deposit (buoyancy: exactly
    minus the derivative of sum_c p_c Vs_c), so that every pressure mode the
    deposit creates pushes back on the balls (doc/meshDarcy.md, "k -> 0").
    n is the porosity of the centre's cell (kernel: its kernel mean),
    clamped to [0, darcyCoeffs.maxPorosity] (default 0.9, i.e. at most
    10 V_p |grad p|) so that a nearly empty cell cannot make 1/(1-n) blow up.

    Walls: patchForce = sum_f p_f Sf over a patch.

SourceFiles
    particleFluidForce.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_particleFluidForce_H
#define poroDem_particleFluidForce_H

#include "particleCellLocator.H"
#include "solidVolumeKernel.H"
#include "volFields.H"
#include "surfaceFields.H"

#include <vector>

namespace Foam
{
namespace poroDem
{

class particleFluidForce
{
public:

    enum class forceModel { darcy, buoyancy, none };
    enum class interpolationMethod { cell, cellPoint, faceGradient, kernel };

private:

    const fvMesh& mesh_;
    const particleCellLocator& locator_;
    forceModel force_;
    interpolationMethod interpolation_;
    scalar maxPorosity_;
    //- The mapping's kernel (pressureInterpolation kernel)
    const solidVolumeKernel* kernel_;
    //- The mesh's gradients to the cell's (meshFrame::scale: the mesh lags
    //  the walls' stretch); one: none
    vector gradientScale_ = vector::one;

    //- grad(p) at x in cell celli from the face-normal gradients sn
    //  (faceGradient): (sum w S S/|S|)^-1 sum w S sn, w = 1/distance to the
    //  face plane; exact for a uniform gradient
    vector faceGradient
    (
        const surfaceScalarField& sn,
        const point& x,
        const label celli
    ) const;

    //- The kernel, which must have mapped once (FatalError otherwise)
    const solidVolumeKernel& readyKernel() const;

    //- The kernel's weights and gradients of ball i (kept: kernel.synced)
    void weighWithGradients
    (
        const solidVolumeKernel& kernel, bool kept, const dem::Particles& particles, std::size_t i
    ) const;

    //- Both fluidForces: gradP is read only by cell and cellPoint (may be
    //  null otherwise)
    void forces
    (
        const volScalarField& p,
        const volVectorField* gradP,
        const volScalarField& porosity,
        const dem::Particles& particles,
        std::vector<dem::Vec3>& F
    ) const;

    //- fluidForces with pressureInterpolation kernel
    void kernelForces
    (
        const volScalarField& p,
        const volScalarField& porosity,
        const dem::Particles& particles,
        std::vector<dem::Vec3>& F
    ) const;

public:

    //- maxPorosity: darcyCoeffs.maxPorosity (checked by the caller)
    particleFluidForce
    (
        const fvMesh& mesh,
        const particleCellLocator& locator,
        forceModel force,
        interpolationMethod interpolation,
        scalar maxPorosity,
        const solidVolumeKernel* kernel = nullptr
    );

    particleFluidForce(const particleFluidForce&) = delete;
    void operator=(const particleFluidForce&) = delete;

    forceModel model() const { return force_; }
    interpolationMethod interpolation() const { return interpolation_; }
    scalar maxPorosity() const { return maxPorosity_; }

    //- The forces in the cell from the gradients on a lagging mesh
    void setGradientScale(const vector& s) { gradientScale_ = s; }

    //- Pressure at each particle centre
    void particlePressure
    (
        const volScalarField& p,
        const dem::Particles& particles,
        std::vector<double>& pp
    ) const;

    //- Fluid force on each particle (the force model), not added
    void fluidForces
    (
        const volScalarField& p,
        const volScalarField& porosity,
        const dem::Particles& particles,
        std::vector<dem::Vec3>& F
    ) const;

    //- The same with gradP = fvc::grad(p) given (meshDarcy: the one the
    //  next solve's non-orthogonal correction reuses, darcyPressure::gradP)
    void fluidForces
    (
        const volScalarField& p,
        const volVectorField& gradP,
        const volScalarField& porosity,
        const dem::Particles& particles,
        std::vector<dem::Vec3>& F
    ) const;

    //- Pressure force of the fluid on the wall behind patch patchi:
    //  sum over its faces p_f Sf (Sf out of the fluid, into the wall)
    static vector patchForce(const volScalarField& p, label patchi);
};

} // End namespace poroDem
} // End namespace Foam

#endif
