#include "skeletonSolid.H"

#include <algorithm>
#include <utility>

namespace Foam
{
namespace poroDem
{

namespace
{
std::vector<dem::ParticleId> idsOf(const dem::Particles& particles, const std::vector<char>& mask)
{
    std::vector<dem::ParticleId> ids;
    for (std::size_t i = 0; i < mask.size(); ++i) if (mask[i]) ids.push_back(particles.id[i]);
    std::sort(ids.begin(), ids.end());
    return ids;
}
}


skeletonSolid::skeletonSolid(const dictionary& coeffs)
:
    minContacts_(coeffs.getOrDefault<label>("skeletonMinContacts", 2)),
    minShare_(coeffs.getOrDefault<scalar>("skeletonMinShare", 0.3))
{
    if (minContacts_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "skeletonMinContacts " << minContacts_ << " in " << coeffs.name()
            << " must be at least 1" << exit(FatalIOError);
    }
    if (!(minShare_ > 0 && minShare_ <= 1))
    {
        FatalIOErrorInFunction(coeffs)
            << "skeletonMinShare " << minShare_ << " in " << coeffs.name()
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
}


std::vector<char> skeletonSolid::rattlerMask(const dem::World& world) const
{
    const std::vector<int> contacts(world.contactCounts());
    std::vector<char> rattler(contacts.size());
    for (std::size_t i = 0; i < contacts.size(); ++i)
    {
        rattler[i] = contacts[i] < minContacts_;
    }
    return rattler;
}


std::vector<char> skeletonSolid::lastRattlers(const dem::Particles& particles) const
{
    std::vector<char> mask(particles.size());
    for (std::size_t i = 0; i < mask.size(); ++i)
    {
        mask[i] = std::binary_search(rattlerIds_.begin(), rattlerIds_.end(), particles.id[i]);
    }
    return mask;
}


void skeletonSolid::start(const dem::World& world, particleMeshMap& map, const scalarField& Vs)
{
    const std::vector<char> rattler(rattlerMask(world));
    scalarField Vr;
    map.solidVolume(world.particles, Vr, &rattler);
    VsSkeleton_ = Vs - Vr;
    rattlerIds_ = idsOf(world.particles, rattler);
}


tmp<scalarField> skeletonSolid::solidChange
(
    const dem::World& world,
    particleMeshMap& map,
    const fvMesh& mesh,
    const scalarField& Vs,
    const scalarField& dVsAll
)
{
    // Counted, the rattlers drifting up the 1D column removed the storage
    // of its lower fifth (doc/meshDarcy.md).
    const dem::Particles& P = world.particles;
    const std::vector<char> was(lastRattlers(P));
    const std::vector<char> is(rattlerMask(world));
    scalarField Vr;
    map.solidVolume(P, Vr, &was);
    const scalarField VsSkeleton(Vs - Vr);

    tmp<scalarField> tdVs(new scalarField(dVsAll));
    scalarField& dVs = tdVs.ref();
    forAll(dVs, celli)
    {
        // A cell with little skeleton keeps all balls' change: the scale
        // Vs/Vs_skeleton would amplify the skeleton's mapping noise (with
        // up to 10x the undrained triaxial tutorial collapsed at 1.9 %)
        if (VsSkeleton[celli] > minShare_*Vs[celli])
        {
            dVs[celli] = (VsSkeleton[celli] - VsSkeleton_[celli])*Vs[celli]/VsSkeleton[celli];
        }
    }
    // The solid's volume is conserved: no net change
    const scalarField& V = mesh.V().field();
    dVs -= V*gSum(dVs)/gSum(V);

    // The skeleton of this step for the next one: add the balls that left
    // the rattlers, remove those that became rattlers
    std::vector<char> becameRattler(P.size()), leftRattlers(P.size());
    bool changed = false;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        becameRattler[i] = is[i] && !was[i];
        leftRattlers[i] = was[i] && !is[i];
        changed = changed || becameRattler[i] || leftRattlers[i];
    }
    VsSkeleton_ = VsSkeleton;
    if (changed)
    {
        scalarField VsBecame, VsLeft;
        map.solidVolume(P, VsBecame, &becameRattler);
        map.solidVolume(P, VsLeft, &leftRattlers);
        VsSkeleton_ += VsLeft - VsBecame;
        rattlerIds_ = idsOf(P, is);
    }
    return tdVs;
}


void skeletonSolid::restore(const scalarField& VsSkeleton, const std::vector<dem::ParticleId>& rattlerIds)
{
    VsSkeleton_ = VsSkeleton;
    rattlerIds_ = rattlerIds;
}

} // End namespace poroDem
} // End namespace Foam
