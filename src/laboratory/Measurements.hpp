// Triaxial measurements: wall-based stresses, strains from the consolidated
// state, void ratio, coordination number, Love-Weber average stress, the
// unbalanced-force ratio and both stress-path measures (NOTES.md):
// MIT s' = (s1' + s3')/2, t = (s1' - s3')/2; Cambridge p' = (s1' + 2 s3')/3,
// q = s1' - s3'. Compression positive.
#pragma once

#include "laboratory/TriaxialCell.hpp"

#include <Eigen/Core>

namespace lab
{
struct TriaxialState
{
    double time = 0.0;
    double axialStrain = 0.0;       // (H0 - H)/H0
    double volumetricStrain = 0.0;  // (V0 - V)/V0
    double voidRatio = 0.0;
    double sigma1 = 0.0, sigma3 = 0.0;        // total
    double sigma1Eff = 0.0, sigma3Eff = 0.0;  // effective
    double porePressure = 0.0;
    double sEff = 0.0, t = 0.0;   // MIT
    double pEff = 0.0, q = 0.0;   // Cambridge
    double coordination = 0.0;
};

// The contact-based measurements see the contacts through the world's
// neighbour list (World::forEachContact): it must have been built (any step
// does it, or NeighbourList::update); with no list they see no contacts.

// Volume of the solid (sum of sphere volumes).
double solidVolume(const dem::World& world);
// Mean number of particle-particle contacts per particle: 2 (touching pairs)/N.
double coordinationNumber(const dem::World& world);
// Mean |net force| over the free particles (the force array of the last step,
// gravity and coupling forces included) over the mean |contact force| of all
// touching particle-particle and particle-wall contacts. 0 in static
// equilibrium, and 0 when there are no contacts.
double unbalancedForceRatio(const dem::World& world);
// Love-Weber average stress -(1/V) sum_particles sum_c f_c (x) l_c, symmetrised,
// with l_c the branch vector from the particle centre to the contact point:
// a pair contributes f_a (x) (x_b - x_a), a wall contact f (x) (x_c - x_a) with
// x_c as World::forEachContact reports it. Compression positive (f_c on a
// compressed particle points against l_c). Throws for volume <= 0.
Eigen::Matrix3d loveWeberStress(const dem::World& world, double volume);

class TriaxialMeasurement
{
public:
    // Reference state (H0, V0) for the strains: the start of shearing.
    void setReference(const TriaxialCell& cell);
    // Restart: the reference as saved.
    void setReference(double h0, double v0) { h0_ = h0; v0_ = v0; }
    double referenceHeight() const { return h0_; }
    double referenceVolume() const { return v0_; }

    // The pore pressure u is supplied by the coupling (0 when dry/drained);
    // effective = total - u. Strains are 0 until setReference is called.
    TriaxialState measure(const TriaxialCell& cell, double porePressure) const;

private:
    double h0_ = 0.0, v0_ = 0.0;
};
}
