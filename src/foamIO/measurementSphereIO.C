// couplingModel measurementSphere: its coefficients and the water it reads
// (triaxialIO.H: newMeasurementSphereCoupling, a reader of the table of
// couplings).
#include "triaxialIO.H"
#include "demDictionaries.H"
#include "IOdictionary.H"

#include "dem/Error.hpp"
#include "laboratory/MeasurementSphereCoupling.hpp"
#include "laboratory/Measurements.hpp"
#include "demGuard.H"
#include "waterProperties.H"

#include <utility>
#include <vector>

namespace Foam
{
namespace demIO
{

namespace
{
// measurementSphereCoeffs: radiusRatio required (the paper's value is a
// choice, not a default), unknown ones rejected. The water comes from
// constant/transportProperties, as for meshDarcy (waterProperties.H); Ew is
// the water's fluidBulkModulus under `waterStrain pores`, and the paper's
// apparent modulus of the sphere's strain, sphereModulus, under `waterStrain
// sphere` (doc/porePressure.md: which is which).
porePressure::MeasurementSphereParameters readMeasurementSphereCoeffs(const dictionary& dict, const Time& runTime)
{
    if (!dict.found("measurementSphereCoeffs"))
    {
        FatalIOErrorInFunction(dict)
            << "couplingModel measurementSphere needs a sub-dictionary "
            << "measurementSphereCoeffs { radiusRatio; sphereModulus (waterStrain sphere); } in "
            << dict.name() << " and the water in constant/transportProperties" << exit(FatalIOError);
    }
    const dictionary& c = dict.subDict("measurementSphereCoeffs");
    // The water's entries moved to constant/transportProperties (one water
    // dictionary for both couplings): no silent aliases.
    const std::vector<std::pair<const char*, const char*>> moved
    {
        {"waterModulus", "sphereModulus in measurementSphereCoeffs (waterStrain sphere: the paper's Ew acting"
            " on the sphere's strain) or fluidBulkModulus in constant/transportProperties (waterStrain pores:"
            " the water's bulk modulus)"},
        {"conductivity", "permeability (hydraulic conductivity [m/s]) in constant/transportProperties"},
        {"waterDensity", "rhoW in constant/transportProperties"},
        {"gravity", "g in constant/transportProperties"},
    };
    for (const auto& [old, now] : moved)
    {
        if (c.found(old))
        {
            FatalIOErrorInFunction(c)
                << "Entry '" << old << "' in " << c.name() << " has moved: use " << now
                << exit(FatalIOError);
        }
    }
    // Optional readings (MeasurementSpheres.hpp): strainMeasure, volumeBalance, waterStrain, poreForces,
    // wallElements, intersectingBalls, couplingInterval
    checkEntries(c, wordList{"sphereModulus", "radiusRatio",
                             "wallElements", "intersectingBalls", "strainMeasure", "volumeBalance", "waterStrain",
                             "poreForces", "couplingInterval"});
    if (!c.found("radiusRatio"))
    {
        FatalIOErrorInFunction(c)
            << "Missing entry radiusRatio (measurement sphere radius / ball radius; the paper: 2) in "
            << c.name() << exit(FatalIOError);
    }
    porePressure::MeasurementSphereParameters p;
    if (c.found("waterStrain"))
    {
        const word w = c.get<word>("waterStrain");
        p.waterStrain = guarded(c, [&] { return porePressure::parseWaterStrain(w); });
    }
    const bool pores = p.waterStrain == porePressure::MeasurementSphereParameters::WaterStrain::pores;

    const autoPtr<IOdictionary> transport = optionalDictionary(runTime, "transportProperties");
    if (!transport)
    {
        FatalIOErrorInFunction(c)
            << "couplingModel measurementSphere reads the water from constant/transportProperties,"
            << " which does not exist: give permeability [m/s], rhoW [kg/m3] and g [m/s2]"
            << (pores ? " and fluidBulkModulus [Pa] (waterStrain pores)" : "") << exit(FatalIOError);
    }
    // (porosity: meshDarcy's and darcyFoam's uniform n, unused here)
    const waterProperties water = readWaterProperties(*transport, pores, {"porosity"});
    if (pores)
    {
        if (c.found("sphereModulus"))
        {
            FatalIOErrorInFunction(c)
                << "sphereModulus in " << c.name() << " is the modulus of waterStrain sphere; with waterStrain"
                << " pores the water's fluidBulkModulus of constant/transportProperties acts: remove it"
                << exit(FatalIOError);
        }
        p.waterModulus = water.fluidBulkModulus;
    }
    else
    {
        if (!c.found("sphereModulus"))
        {
            FatalIOErrorInFunction(c)
                << "Missing entry sphereModulus in " << c.name() << ": under waterStrain sphere (the default)"
                << " the paper's Ew acts on the strain of the measurement sphere (2.1e6 Pa in the paper);"
                << " it is not the water's bulk modulus (fluidBulkModulus, used by waterStrain pores)"
                << exit(FatalIOError);
        }
        p.waterModulus = readBounded(c, "sphereModulus", false, 1e13, "Pa");
    }
    p.conductivity = water.permeability;
    p.waterDensity = water.rhoW;
    p.gravity = water.g;
    p.radiusRatio = c.get<scalar>("radiusRatio");
    p.intersectingBalls = c.getOrDefault<bool>("intersectingBalls", p.intersectingBalls);
    p.couplingInterval = readCountOrDefault(c, "couplingInterval", p.couplingInterval, 1);
    // Optional named readings: parse(name) throws dem::Error listing the valid names
    auto readChoice = [&c](const char* entry, auto& field, auto parse)
    {
        if (c.found(entry))
        {
            const word w = c.get<word>(entry);
            field = guarded(c, [&] { return parse(w); });
        }
    };
    readChoice("poreForces", p.poreForces, porePressure::parsePoreForces);
    readChoice("volumeBalance", p.volumeBalance, porePressure::parseVolumeBalance);
    readChoice("strainMeasure", p.strainMeasure, porePressure::parseStrainMeasure);
    readChoice("wallElements", p.wallElements, porePressure::parseWallElements);
    guarded(c, [&] { p.check(); return 0; });
    // R = radiusRatio r: a sphere no larger than its ball holds no pore water
    // and reaches only overlapping neighbours (the paper: 2)
    if (!(p.radiusRatio > 1))
    {
        FatalIOErrorInFunction(c)
            << "radiusRatio " << p.radiusRatio << " in " << c.name() << ": the measurement sphere"
            << " (radius radiusRatio x ball radius) must be larger than its ball, radiusRatio > 1"
            << " (the paper: 2)" << exit(FatalIOError);
    }
    return p;
}
}


std::unique_ptr<lab::PorePressureCoupling> newMeasurementSphereCoupling
(
    const dictionary& dict,
    const Time& runTime,
    const dem::World& world,
    const lab::TriaxialCell* cell
)
{
    const porePressure::MeasurementSphereParameters parameters = readMeasurementSphereCoeffs(dict, runTime);
    std::unique_ptr<lab::PorePressureCoupling> coupling =
        guarded(dict, [&] { return std::make_unique<lab::MeasurementSphereCoupling>(parameters); });

    if (const auto* ms = dynamic_cast<const lab::MeasurementSphereCoupling*>(coupling.get()))
    {
        const porePressure::MeasurementSphereParameters& p = ms->spheres().parameters();
        Info<< "Measurement spheres: Ew " << p.waterModulus << " Pa, k " << p.conductivity
            << " m/s, rho_w " << p.waterDensity << " kg/m3, g " << p.gravity
            << " m/s2, R/r " << p.radiusRatio << ", update every " << p.couplingInterval
            << " DEM step(s); inactive until shearing starts (drained consolidation)" << nl;
        // The explicit exchange on the start-up configuration (the library
        // sub-cycles each DEM step automatically when dt exceeds the limit).
        const auto e = ms->exchangeLimit(world);
        Info<< "Darcy exchange: limit " << e.limit << " s, exchange step " << e.timeStep
            << " s, sub-cycles " << e.subCycles << " (" << label(e.pairs)
            << " overlapping sphere pairs at start-up)" << nl;
        // The water spring against the DEM step (MeasurementSphereCoupling.hpp):
        // an explicit spring above its limit blows the specimen up (Ew 2.1e9
        // at deltaT 6e-6 s ran to p' < 0 and phi' = 90 deg). Refused, not
        // lowered: the step is the user's and the fix may be Ew.
        const scalar n = cell && cell->volume() > 0
            ? max(1e-3, 1 - lab::solidVolume(world)/cell->volume()) : 1;
        const auto w = ms->waterSpringLimit(world, n);
        Info<< "Measurement spheres: water spring omega " << w.omega << " 1/s (k_w " << w.stiffness
            << " N/m on the lightest ball), DEM step limit " << w.timeStepLimit << " s (deltaT "
            << world.timeStep() << " s, couplingInterval " << p.couplingInterval << ")" << nl;
        if (w.exceeded)
        {
            const dictionary& c = dict.subDict("measurementSphereCoeffs");
            const bool pores = p.waterStrain == porePressure::MeasurementSphereParameters::WaterStrain::pores;
            const char* modulus = pores ? "fluidBulkModulus (constant/transportProperties)" : "sphereModulus";
            FatalIOErrorInFunction(c)
                << "Ew = " << modulus << " " << p.waterModulus << " Pa: the water spring of the"
                << " measurement spheres (omega " << w.omega << " 1/s, k_w ~ 3 Ew pi r^2/L = " << w.stiffness
                << " N/m per ball; doc/porePressure.md) limits the DEM step to " << w.timeStepLimit
                << " s, but deltaT is " << world.timeStep() << " s (system/controlDict) with couplingInterval "
                << p.couplingInterval << nl
                << "    Use deltaT <= " << w.timeStepLimit << " s";
            if (w.maxWaterModulus > 0)
            {
                FatalIOError
                    << ", or " << modulus << " <= " << w.maxWaterModulus
                    << " Pa (the paper reduces Ew to 2.1e6 Pa for this reason)";
            }
            else
            {
                // the contacts alone use up the stable step at this deltaT
                FatalIOError<< " (no smaller " << modulus << " is stable at this deltaT)";
            }
            FatalIOError
                << (p.couplingInterval > 1 ? ", or a smaller couplingInterval" : "") << exit(FatalIOError);
        }
    }
    return coupling;
}

} // End namespace demIO
} // End namespace Foam
