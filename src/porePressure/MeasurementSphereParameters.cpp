#include "porePressure/MeasurementSphereParameters.hpp"

#include "dem/Error.hpp"

namespace porePressure
{
void MeasurementSphereParameters::check() const
{
    if (!(radiusRatio > 0.0)) dem::fail("measurement spheres: radiusRatio must be > 0, got ", radiusRatio);
    if (!(waterModulus > 0.0)) dem::fail("measurement spheres: Ew must be > 0, got ", waterModulus);
    if (!(conductivity >= 0.0)) dem::fail("measurement spheres: k must be >= 0, got ", conductivity);
    if (!(waterDensity > 0.0) || !(gravity > 0.0))
        dem::fail("measurement spheres: rho_w and g must be > 0, got ", waterDensity, " and ", gravity);
    if (!(rankTolerance > 0.0 && rankTolerance < 1.0))
        dem::fail("measurement spheres: rankTolerance must be in (0, 1), got ", rankTolerance);
    if (couplingInterval < 1)
        dem::fail("measurement spheres: couplingInterval must be >= 1 (DEM steps per update), got ", couplingInterval);
}

namespace
{
// The enum value at the position of `name` in `names` (same order as the
// enum's values); dem::Error listing the valid names otherwise.
template<class E>
E parseChoice(const char* entry, const std::string& name, const std::vector<std::string>& names)
{
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<E>(i);
    std::string valid;
    for (const auto& n : names) valid += " " + n;
    dem::fail("measurement spheres: unknown ", entry, " '", name, "'; valid:", valid);
    return E{};
}
}

// Name lists in the order of the enums' values (parseChoice relies on it).
const std::vector<std::string>& wallElementNames()
{
    static const std::vector<std::string> names{"wallVelocity", "none"};
    return names;
}

MeasurementSphereParameters::WallElements parseWallElements(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::WallElements>("wallElements", name, wallElementNames());
}

const std::vector<std::string>& strainMeasureNames()
{
    static const std::vector<std::string> names{"velocityFit", "solidFraction"};
    return names;
}

MeasurementSphereParameters::StrainMeasure parseStrainMeasure(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::StrainMeasure>("strainMeasure", name, strainMeasureNames());
}

const std::vector<std::string>& waterStrainNames()
{
    static const std::vector<std::string> names{"sphere", "pores"};
    return names;
}

MeasurementSphereParameters::WaterStrain parseWaterStrain(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::WaterStrain>("waterStrain", name, waterStrainNames());
}

const std::vector<std::string>& poreForceNames()
{
    static const std::vector<std::string> names{"paper", "effectiveStress"};
    return names;
}

MeasurementSphereParameters::PoreForces parsePoreForces(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::PoreForces>("poreForces", name, poreForceNames());
}

const std::vector<std::string>& volumeBalanceNames()
{
    static const std::vector<std::string> names{"none", "specimen"};
    return names;
}

MeasurementSphereParameters::VolumeBalance parseVolumeBalance(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::VolumeBalance>("volumeBalance", name, volumeBalanceNames());
}
}
