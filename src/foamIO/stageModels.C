#include "triaxialIO.H"
#include "demDictionaries.H"
#include "demGuard.H"

#include "laboratory/CyclicTriaxialStage.hpp"
#include "dem/SphereGeometry.hpp"

// The stages of constant/loadingProperties: the table of stage types and
// their readers (entries, derived limits).

namespace Foam
{
namespace demIO
{

namespace
{
// A target stress whose mean contact force, about sigma d^2, overlaps the
// balls by more than 10 % of their diameter (sigma d^2/k_n > 0.1 d) is
// outside the range of a linear contact law: refused, naming the entry.
void checkStressOverlap(const dictionary& s, const char* key, scalar sigma, const dem::World& world)
{
    const dem::ContactModel& m = world.particleContact;
    if (m.normal != dem::NormalType::linear || !(m.kn > 0)) return;
    // (every rank takes part in the sums, owning particles or not)
    std::vector<double> sums{0.0, double(world.particles.size())};
    for (std::size_t i = 0; i < world.particles.size(); ++i) sums[0] += world.particles.radius[i];
    world.sumOverRanks(sums);
    if (sums[1] == 0) return;
    const scalar d = 2*sums[0]/sums[1];
    const scalar overlap = sigma*d*d/m.kn;
    if (overlap > 0.1*d)
    {
        FatalIOErrorInFunction(s)
            << key << " " << sigma << " Pa in " << s.name() << ": the mean contact overlap, about"
            << " sigma d^2/k_n = " << overlap << " m, is " << 100*overlap/d << " % of the mean ball diameter d "
            << d << " m (contact stiffness k_n " << m.kn << " N/m), above 10 %" << nl
            << "    The largest stress this contact law represents is about " << 0.1*m.kn/d << " Pa"
            << exit(FatalIOError);
    }
}

// A wall rate that moves the wall more than maxStepMotion x the smallest
// radius in one DEM step is refused, naming the entry (the wall would jump
// into the balls: contact forces from the jump, not from the loading).
void checkWallRate(const dictionary& s, const char* key, scalar rate, const char* what, const dem::World& world)
{
    const scalar dt = world.timeStep(), rMin = minRadius(world);
    if (!(rMin > 0) || !(dt > 0)) return;
    if (!(mag(rate)*dt <= maxStepMotion*rMin))
    {
        FatalIOErrorInFunction(s)
            << key << " " << rate << " m/s in " << s.name() << " moves " << what << " " << mag(rate)*dt
            << " m per DEM step (deltaT " << dt << " s), more than " << 100*maxStepMotion
            << " % of the smallest ball radius " << rMin << " m" << nl
            << "    The limit is " << key << " <= " << maxStepMotion*rMin/dt << " m/s at this deltaT"
            << exit(FatalIOError);
    }
}
}


namespace
{
// The consolidation stages (isotropicConsolidation, oedometricLoading)
std::unique_ptr<lab::Stage> newConsolidationStage(const stageInput& in)
{
    const dictionary& s = in.dict;
    checkEntries(s, {"type", "stress", "tolerance", "unbalancedForceRatio", "maxTime",
        "servoAlpha", "maxWallRate", "drained", "minTime", "loadRate", "stressRatio", "rolling", "rollingLimit"});
    lab::ConsolidationSpec c;
    c.stress = s.get<scalar>("stress");
    c.tolerance = s.getOrDefault<scalar>("tolerance", c.tolerance);
    c.unbalancedForceRatio = s.getOrDefault<scalar>("unbalancedForceRatio", c.unbalancedForceRatio);
    c.maxTime = s.getOrDefault<scalar>("maxTime", c.maxTime);
    c.servoAlpha = s.getOrDefault<scalar>("servoAlpha", c.servoAlpha);
    c.maxWallRate = s.getOrDefault<scalar>("maxWallRate", c.maxWallRate);
    // drained no: undrained isotropic loading, the coupling's fluid on
    c.drained = s.getOrDefault<bool>("drained", c.drained);
    // oedometricLoading: bottom plate and cylinder fixed, the top plate servo-controlled
    c.oedometric = s.get<word>("type") == "oedometricLoading";
    c.minTime = s.getOrDefault<scalar>("minTime", c.minTime);
    c.loadRate = s.getOrDefault<scalar>("loadRate", c.loadRate);
    // anisotropicConsolidation: K = sigma3/sigma1 (required there, refused elsewhere)
    c.anisotropic = s.get<word>("type") == "anisotropicConsolidation";
    if (c.anisotropic)
    {
        c.stressRatio = s.get<scalar>("stressRatio");
    }
    else if (s.found("stressRatio"))
    {
        FatalIOErrorInFunction(s)
            << "stressRatio in " << s.name() << " is an entry of type anisotropicConsolidation, not "
            << s.get<word>("type") << exit(FatalIOError);
    }
    if (!c.drained && !dynamic_cast<lab::UndrainedLoading*>(&in.coupling))
    {
        std::string which;
        forAll(in.undrainedCouplings, i)
        {
            which += (i ? " or " : " ") + std::string(in.undrainedCouplings[i]);
        }
        FatalIOErrorInFunction(s)
            << s.get<word>("type") << " with drained no (undrained isotropic loading) needs a coupling"
            << " that loads the walls with the pore pressure (couplingModel" << which.c_str()
            << "), not " << in.coupling.type() << exit(FatalIOError);
    }
    auto stage = guarded(s, [&] { return std::make_unique<lab::ConsolidationStage>(in.cell, c, &in.coupling); });
    checkStressOverlap(s, "stress", c.stress/min(c.stressRatio, scalar(1)), in.cell.world());
    checkWallRate(s, "maxWallRate", c.maxWallRate, "a servo-controlled wall up to", in.cell.world());
    return stage;
}

std::unique_ptr<lab::Stage> newShearStage(const stageInput& in)
{
    const dictionary& s = in.dict;
    checkEntries(s, {"type", "axialRate", "axialStrain", "confiningStress", "rolling", "rollingLimit"});
    lab::ShearSpec c;
    c.axialRate = s.getOrDefault<scalar>("axialRate", c.axialRate);
    c.maxAxialStrain = s.getOrDefault<scalar>("axialStrain", c.maxAxialStrain);
    c.confiningStress = s.get<scalar>("confiningStress");
    auto stage = guarded(s, [&] { return std::make_unique<lab::ShearStage>(in.cell, c, in.coupling); });
    checkStressOverlap(s, "confiningStress", c.confiningStress, in.cell.world());
    checkWallRate(s, "axialRate", c.axialRate, "the top plate", in.cell.world());
    return stage;
}

// The fewest DEM steps in a loading period of cyclicTriaxial. The plate
// servo's peaks depend on it (tests/laboratory/testCyclicStage.cpp, drained,
// q_cyc 5 kPa about q0 10 kPa, the paper's law): 16000 steps a period
// within 3.5 % of the amplitude, 8000 about 10 %, 4000 30 %, 2000 100 %
// (the plate contacts, the specimen's compliance and its inertia in one
// loop: a stress wave crosses the specimen in ~70 steps). Below 15000 steps
// the 5 % criterion is not met.
constexpr label minStepsPerPeriod = 15000;

std::unique_ptr<lab::Stage> newCyclicStage(const stageInput& in)
{
    const dictionary& s = in.dict;
    checkEntries(s, {"type", "control", "csr", "deviatorAmplitude", "strainAmplitude", "waveform", "period",
        "confiningStress", "porePressureRatio", "doubleAmplitudeStrain", "maxCycles", "servoAlpha",
        "maxWallRate", "integralSteps", "rolling", "rollingLimit"});
    lab::CyclicSpec c;
    const word control = s.found("control") ? readModelName(s, "control", {"stress", "strain"}) : word("stress");
    c.control = control == "strain" ? lab::CyclicSpec::Control::strain : lab::CyclicSpec::Control::stress;
    c.waveform = (s.found("waveform") ? readModelName(s, "waveform", {"sine", "triangle"}) : word("sine"))
        == "triangle" ? lab::CyclicSpec::Waveform::triangle : lab::CyclicSpec::Waveform::sine;
    // The amplitude entries of the control (the others refused, not ignored)
    const wordList amplitudes = c.control == lab::CyclicSpec::Control::stress
        ? wordList{"csr", "deviatorAmplitude"} : wordList{"strainAmplitude"};
    for (const word key : {"csr", "deviatorAmplitude", "strainAmplitude"})
    {
        if (s.found(key) && !amplitudes.found(key))
        {
            FatalIOErrorInFunction(s)
                << key << " in " << s.name() << " is not an amplitude of control " << control
                << "; its amplitude is " << (amplitudes.size() == 1 ? "" : "one of ") << amplitudes
                << exit(FatalIOError);
        }
    }
    if (c.control == lab::CyclicSpec::Control::stress && s.found("csr") == s.found("deviatorAmplitude"))
    {
        FatalIOErrorInFunction(s)
            << "control stress in " << s.name() << " needs exactly one amplitude: csr (q_cyc/(2 sigma'3,0))"
            << " or deviatorAmplitude (q_cyc [Pa])" << exit(FatalIOError);
    }
    for (const word& key : amplitudes)
    {
        if (!s.found(key)) continue;
        const scalar a = s.get<scalar>(key);
        if (!(a > 0) || !std::isfinite(a))
        {
            FatalIOErrorInFunction(s) << key << " " << a << " in " << s.name() << " must be positive"
                << exit(FatalIOError);
        }
    }
    c.csr = s.getOrDefault<scalar>("csr", 0);
    c.deviatorAmplitude = s.getOrDefault<scalar>("deviatorAmplitude", 0);
    c.strainAmplitude = c.control == lab::CyclicSpec::Control::strain ? s.get<scalar>("strainAmplitude") : 0;
    c.period = s.get<scalar>("period");
    c.confiningStress = s.get<scalar>("confiningStress");
    c.porePressureRatio = s.getOrDefault<scalar>("porePressureRatio", 0);
    c.doubleAmplitudeStrain = s.getOrDefault<scalar>("doubleAmplitudeStrain", 0);
    // Required: every cyclic stage ends
    c.maxCycles = readCount(s, "maxCycles", 1);
    c.servoAlpha = s.getOrDefault<scalar>("servoAlpha", c.servoAlpha);
    c.maxWallRate = s.getOrDefault<scalar>("maxWallRate", c.maxWallRate);
    c.integralSteps = s.getOrDefault<scalar>("integralSteps", c.integralSteps);
    for (const word key : {"porePressureRatio", "doubleAmplitudeStrain"})
    {
        if (s.found(key) && !(s.get<scalar>(key) > 0))
        {
            FatalIOErrorInFunction(s) << key << " " << s.get<scalar>(key) << " in " << s.name()
                << " must be positive (leave it out to not use the criterion)" << exit(FatalIOError);
        }
    }
    if (!(c.period > 0) || !std::isfinite(c.period))
    {
        FatalIOErrorInFunction(s) << "period " << c.period << " s in " << s.name() << " must be positive"
            << exit(FatalIOError);
    }
    const scalar dt = in.cell.world().timeStep();
    if (dt > 0 && c.period < minStepsPerPeriod*dt)
    {
        FatalIOErrorInFunction(s)
            << "period " << c.period << " s in " << s.name() << " is " << c.period/dt << " DEM steps (deltaT "
            << dt << " s), fewer than " << minStepsPerPeriod << nl
            << "    With fewer steps the plate servo misses the amplitude by more than 5 % (measured: 8000 steps"
            << " about 10 %, 4000 30 %): the specimen is loaded dynamically." << nl
            << "    Use period >= " << minStepsPerPeriod*dt << " s at this deltaT" << exit(FatalIOError);
    }
    auto stage = guarded(s, [&] { return std::make_unique<lab::CyclicTriaxialStage>(in.cell, c, in.coupling); });
    checkStressOverlap(s, "confiningStress", c.confiningStress, in.cell.world());
    if (c.control == lab::CyclicSpec::Control::stress)
    {
        checkWallRate(s, "maxWallRate", c.maxWallRate, "the top plate up to", in.cell.world());
    }
    else
    {
        // The plate's peak speed: eps_cyc H 2 pi/T (sine), 4 eps_cyc H/T (triangle)
        const scalar k = c.waveform == lab::CyclicSpec::Waveform::sine ? 2*dem::pi : 4;
        const scalar rate = k*c.strainAmplitude*in.cell.height()/c.period, rMin = minRadius(in.cell.world());
        if (dt > 0 && rMin > 0 && !(rate*dt <= maxStepMotion*rMin))
        {
            FatalIOErrorInFunction(s)
                << "strainAmplitude " << c.strainAmplitude << " with period " << c.period << " s in " << s.name()
                << " moves the top plate at up to " << rate << " m/s, " << rate*dt << " m per DEM step, more than "
                << 100*maxStepMotion << " % of the smallest ball radius " << rMin << " m" << nl
                << "    Lower strainAmplitude or lengthen the period" << exit(FatalIOError);
        }
    }
    return stage;
}
}


const std::vector<stageModel>& stageModels()
{
    // The one table of stage types: a new stage is one row here
    static const std::vector<stageModel> models
    {
        {"isotropicConsolidation", newConsolidationStage},
        {"oedometricLoading", newConsolidationStage},
        {"anisotropicConsolidation", newConsolidationStage},
        {"triaxialShear", newShearStage},
        {"cyclicTriaxial", newCyclicStage},
    };
    return models;
}


std::vector<std::unique_ptr<lab::Stage>> readStages
(
    const dictionary& loading,
    lab::TriaxialCell& cell,
    lab::PorePressureCoupling& coupling,
    const wordList& undrainedCouplings
)
{
    wordList names;
    for (const stageModel& m : stageModels()) names.append(m.name);
    std::vector<std::unique_ptr<lab::Stage>> stages;
    const dictionary& dict = loading.subDict("stages");
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Stage '" << e.keyword() << "' must be a sub-dictionary"
                << exit(FatalIOError);
        }
        const dictionary& s = e.dict();
        const word type = readModelName(s, "type", names);
        for (const stageModel& m : stageModels())
        {
            if (m.name == type) stages.push_back(m.create({s, cell, coupling, undrainedCouplings}));
        }
        // Optional for any stage: the rolling model and its limit while it runs (lab::StageRolling)
        if (s.found("rolling"))
        {
            stages.back()->rolling =
                dem::rollingTypeFromName(readModelName(s, "rolling", toWordList(dem::rollingTypeNames())));
        }
        if (s.found("rollingLimit"))
        {
            stages.back()->rollingLimit = s.get<scalar>("rollingLimit");
        }
    }
    if (stages.empty())
    {
        FatalIOErrorInFunction(dict) << "No stages given" << exit(FatalIOError);
    }
    return stages;
}

} // End namespace demIO
} // End namespace Foam
