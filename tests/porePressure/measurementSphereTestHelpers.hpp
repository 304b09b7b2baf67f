// Shared by the measurement-sphere tests (testMeasurementSphere*.cpp):
// lattices of balls of r = 7.5 mm at spacing 1.9 r, so that each default
// sphere (R = 2r) holds its ball and its 6 face neighbours, and a kinematic
// uniform compression.
#pragma once

#include "porePressure/MeasurementSpheres.hpp"
#include "porePressure/StrainRateFit.hpp"

#include "dem/Error.hpp"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace msTest
{
constexpr double pi = 3.14159265358979323846;
constexpr double r = 0.0075;
constexpr double a = 1.9*r;
constexpr double density = 2650.0;

using Walls = std::vector<std::unique_ptr<dem::Wall>>;

// Walls need a valid contact law; the contacts themselves are not evaluated here.
inline dem::ContactModel wallContact()
{
    dem::ContactModel c;
    c.kn = 5.0e6;
    return c;
}

// n^3 balls centred on the origin; `interior` marks balls not on the faces.
inline dem::Particles lattice(int n, std::vector<bool>* interior = nullptr)
{
    dem::Particles p;
    const double c = 0.5*(n - 1);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
            {
                p.add(a*dem::Vec3(i - c, j - c, k - c), r, density);
                if (interior) interior->push_back(i > 0 && j > 0 && k > 0 && i < n - 1 && j < n - 1 && k < n - 1);
            }
    return p;
}

inline void resetForces(dem::Particles& p, Walls& walls)
{
    for (auto& f : p.force) f.setZero();
    for (auto& w : walls) w->resetForces();
}

// Uniform compression v = -rate x of `steps` steps; returns eps_v = 1 - V/V0.
inline double compress(porePressure::MeasurementSpheres& ms, dem::Particles& p, Walls& walls,
                double rate, double dt, int steps)
{
    double stretch = 1.0;
    for (int s = 0; s < steps; ++s)
    {
        for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = -rate*p.x[i];
        for (auto& w : walls) w->setRate(-rate*w->position());  // planes through the origin
        resetForces(p, walls);
        ms.update(p, walls, dt);
        for (std::size_t i = 0; i < p.size(); ++i) p.x[i] += dt*p.v[i];
        for (auto& w : walls) w->advance(dt);
        stretch *= 1.0 - rate*dt;
    }
    return 1.0 - stretch*stretch*stretch;
}
}
