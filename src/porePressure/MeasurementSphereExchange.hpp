// Limits of the Darcy exchange of the measurement spheres
// (MeasurementSphereExchange.cpp: the exchange step of MeasurementSpheres).
#pragma once

namespace porePressure
{
// The diffusion-analogy estimate of the explicit exchange limit,
// dt < rho_w g L^2 / (6 k Ew), with L the sphere spacing.
double diffusionStabilityLimit(double waterDensity, double gravity, double spacing,
                               double conductivity, double waterModulus);
}
