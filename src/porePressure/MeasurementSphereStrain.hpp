// Closed-form volumes of the solidFraction strain measure of the
// measurement spheres (MeasurementSphereStrain.cpp: the strain step of
// MeasurementSpheres).
#pragma once

namespace porePressure
{
// Volume of the part of a ball (radius r) inside a sphere (radius R >= r)
// whose centre is at distance d: the ball, the lens, or zero.
double ballVolumeInSphere(double R, double r, double d);
// Volume of the part of a sphere (radius R) beyond a plane at distance h
// from its centre (h >= 0; zero for h >= R).
double sphereCapVolume(double R, double h);
}
