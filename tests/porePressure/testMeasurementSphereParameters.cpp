// Measurement spheres, parameters (MeasurementSphereParameters): values
// that are not physical are refused with dem::Error.
#include "measurementSphereTestHelpers.hpp"

#include <gtest/gtest.h>

using namespace msTest;

TEST(MeasurementSpheres, BadParametersAreRefused)
{
    porePressure::MeasurementSphereParameters p;
    p.waterModulus = 0.0;
    EXPECT_THROW(porePressure::MeasurementSpheres ms(p), dem::Error);
    porePressure::MeasurementSphereParameters q;
    q.couplingInterval = 0;
    try
    {
        porePressure::MeasurementSpheres ms(q);
        ADD_FAILURE() << "couplingInterval 0 accepted";
    }
    catch (const dem::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("couplingInterval must be >= 1"), std::string::npos) << e.what();
    }
}
