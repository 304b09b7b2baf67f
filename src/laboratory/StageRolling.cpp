#include "laboratory/StageRolling.hpp"
#include "dem/Error.hpp"

namespace lab
{
StageRolling::StageRolling(dem::World& world)
:
    world_(world),
    particleLaw_(world.particleContact)
{
    for (const auto& w : world.walls) wallLaws_.push_back(w->contact());
}

void StageRolling::apply(const std::optional<dem::RollingType>& rolling, const std::optional<double>& rollingLimit,
                         const std::string& stage)
{
    if (rollingLimit && !(*rollingLimit >= 0.0))
        dem::fail("stage ", stage, ": rollingLimit must be >= 0 (0: no limit), got ", *rollingLimit);
    auto lawFor = [&](dem::ContactModel law, const std::string& which) {
        if (rollingLimit) law.rollingLimit = *rollingLimit;
        if (!rolling) return law;
        if (*rolling == dem::RollingType::linearSpring && law.normal != dem::NormalType::none
         && !(law.kr > 0.0) && !(law.etaR > 0.0))
            dem::fail("stage ", stage, ": rolling linearSpring, but the ", which,
                " contact law has no linearSpringCoeffs (kr, etaR) in demProperties");
        law.rolling = *rolling;
        return law;
    };
    const double before = world_.criticalTimeStep();
    world_.particleContact = lawFor(particleLaw_, "ball-ball");
    for (std::size_t w = 0; w < world_.walls.size() && w < wallLaws_.size(); ++w)
        world_.walls[w]->setContact(lawFor(wallLaws_[w], "wall '" + world_.walls[w]->name() + "'"));
    const double after = world_.criticalTimeStep();
    if (after < before && world_.timeStep() > dem::World::maxTimeStepFactor*after)
        dem::fail("stage ", stage, ": with rolling ", dem::nameOf(world_.particleContact.rolling), " the time step ",
            world_.timeStep(), " s exceeds ", dem::World::maxTimeStepFactor, " x the critical step ",
            after, " s; lower deltaT in system/controlDict");
}
}
