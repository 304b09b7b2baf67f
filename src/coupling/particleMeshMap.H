/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::particleMeshMap

Description
    Particle <-> mesh coupling of couplingModel meshDarcy (doc/meshDarcy.md,
    section "Particle-mesh coupling"): reads its entries of meshDarcyCoeffs
    and puts together its three parts, each a class of its own:

    - particleCellLocator  the cell of every particle centre and sample
                           point (incremental walks, octree fallback, hints
                           kept by particle id);
    - solidVolumeMap       particles -> mesh: the solid volume of the spheres
                           in each cell, `mapping` cellCentre, subParticle or
                           kernel (default; solidVolumeKernel);
    - particleFluidForce   mesh -> particles: p at the centres and the fluid
                           force (`particleForce` darcy | buoyancy | none,
                           times `pressureInterpolation` cellPoint | cell |
                           faceGradient | kernel); mesh -> walls: patchForce.

    The methods are described in the parts' headers. A centre outside the
    mesh is a FatalError naming the particle. In parallel (setParallel)
    each rank maps onto its part of the mesh (meshParticleView.H).

    meshDarcyCoeffs entries read here (all optional):
    \verbatim
    mapping                 kernel;         // cellCentre | subParticle | kernel (default)
    subParticleCoeffs       { shells 4; pointsPerShell 16; deposit cell; }
    kernelCoeffs            { support 2; }  // H_c / h_c, >= 1
    particleForce           darcy;          // darcy | buoyancy | none
    darcyCoeffs             { maxPorosity 0.9; }
    pressureInterpolation   cellPoint;      // cellPoint | cell | faceGradient | kernel
    \endverbatim

SourceFiles
    particleMeshMap.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_particleMeshMap_H
#define poroDem_particleMeshMap_H

#include "particleCellLocator.H"
#include "solidVolumeMap.H"
#include "particleFluidForce.H"
#include "Enum.H"

#include <vector>

namespace Foam
{
namespace poroDem
{

class particleMeshMap
{
public:

    using mappingMethod = solidVolumeMap::mappingMethod;
    using depositMethod = solidVolumeMap::depositMethod;
    using forceModel = particleFluidForce::forceModel;
    using interpolationMethod = particleFluidForce::interpolationMethod;
    using searchStatistics = particleCellLocator::searchStatistics;

    static const Enum<mappingMethod> mappingMethodNames;
    static const Enum<forceModel> forceModelNames;
    static const Enum<interpolationMethod> interpolationMethodNames;
    static const Enum<depositMethod> depositMethodNames;

private:

    //- The parts, built in this order from the settings that read() takes
    //  from the dictionary (in the order the entries were always checked)
    struct settings
    {
        solidVolumeMap::settings volume;
        forceModel force = forceModel::darcy;
        interpolationMethod interpolation = interpolationMethod::cellPoint;
        scalar maxPorosity = 0.9;
    };
    static settings read(const dictionary& dict);

    settings settings_;
    particleCellLocator locator_;
    solidVolumeMap volume_;
    particleFluidForce force_;

public:

    //- dict = meshDarcyCoeffs of constant/couplingProperties
    particleMeshMap(const fvMesh& mesh, const dictionary& dict);

    //- No copy
    particleMeshMap(const particleMeshMap&) = delete;
    void operator=(const particleMeshMap&) = delete;


    // Access

        mappingMethod method() const { return volume_.method(); }
        forceModel particleForce() const { return force_.model(); }
        interpolationMethod pressureInterpolation() const { return force_.interpolation(); }
        depositMethod deposit() const { return volume_.deposit(); }
        scalar kernelSupport() const { return volume_.kernelSupport(); }

        //- kernel: support radius H_c of each cell at the last solidVolume
        const scalarField& kernelSupportRadius() const { return volume_.kernelSupportRadius(); }
        scalar maxPorosity() const { return force_.maxPorosity(); }

        //- Sample offsets for a unit radius (empty for cellCentre and kernel)
        const List<vector>& unitSamples() const { return volume_.unitSamples(); }

        const searchStatistics& statistics() const { return locator_.statistics(); }
        void resetStatistics() { locator_.resetStatistics(); }

        //- The parts
        const particleCellLocator& locator() const { return locator_; }
        const solidVolumeMap& volumeMap() const { return volume_; }
        const particleFluidForce& fluidForce() const { return force_; }


    // Particles -> mesh

        //- Solid volume of the particles in each cell [m3] (Vs resized to
        //  nCells); sum = total particle volume to round-off. Call after any
        //  mesh motion.
        void solidVolume(const dem::Particles& particles, scalarField& Vs)
        {
            volume_.solidVolume(particles, Vs, nullptr);
        }

        //- The same for the particles with include[i] != 0 only (one entry
        //  per particle): meshDarcy's rattlers
        void solidVolume
        (
            const dem::Particles& particles,
            scalarField& Vs,
            const std::vector<char>* include
        )
        {
            volume_.solidVolume(particles, Vs, include);
        }


    // Mesh -> particles and walls

        //- kernel: positions x are on a stretch of the mesh the map was
        //  built on, offset + scale x on that mesh (meshStretch::referenceFrame)
        void setKernelFrame(const vector& scale, const vector& offset) { volume_.setKernelFrame(scale, offset); }

        //- A parallel run: the mesh is this rank's part (a centre outside it
        //  is another rank's), and copySum sums a value per particle over
        //  every rank's copy of it (the kernel's normalisation;
        //  meshParticleView::sumOverCopies); mapping kernel only
        void setParallel(std::function<void(std::vector<double>&)> copySum)
        {
            locator_.setPartOfMesh();
            volume_.setCopySum(std::move(copySum));
        }

        //- The mesh lags the walls' stretch: its gradients times s are the
        //  cell's (meshFrame::scale; one: no lag)
        void setGradientScale(const vector& s) { force_.setGradientScale(s); }

        //- Pressure at each particle centre
        void particlePressure
        (
            const volScalarField& p,
            const dem::Particles& particles,
            std::vector<double>& pp
        ) const
        {
            force_.particlePressure(p, particles, pp);
        }

        //- Fluid force on each particle (particleForce model), not added
        void fluidForces
        (
            const volScalarField& p,
            const volScalarField& porosity,
            const dem::Particles& particles,
            std::vector<dem::Vec3>& F
        ) const
        {
            force_.fluidForces(p, porosity, particles, F);
        }

        //- The same with gradP = fvc::grad(p) given
        void fluidForces
        (
            const volScalarField& p,
            const volVectorField& gradP,
            const volScalarField& porosity,
            const dem::Particles& particles,
            std::vector<dem::Vec3>& F
        ) const
        {
            force_.fluidForces(p, gradP, porosity, particles, F);
        }

        //- fluidForces added to particles.force
        void addParticleForces
        (
            const volScalarField& p,
            const volScalarField& porosity,
            dem::Particles& particles
        ) const;

        //- Pressure force of the fluid on the wall behind patch patchi:
        //  sum over its faces p_f Sf (Sf out of the fluid, into the wall)
        static vector patchForce(const volScalarField& p, label patchi)
        {
            return particleFluidForce::patchForce(p, patchi);
        }
};

} // End namespace poroDem
} // End namespace Foam

#endif
