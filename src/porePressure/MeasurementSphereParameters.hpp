// The parameters of the measurement spheres (MeasurementSpheres.hpp): the
// paper's values as defaults, the model choices with their name lists (in
// the order of the enums' values), and their check.
#pragma once

#include <string>
#include <vector>

namespace porePressure
{
struct MeasurementSphereParameters
{
    double radiusRatio = 2.0;       // R / r (paper: 2)
    double waterModulus = 2.1e6;    // Ew [Pa] (paper's reduced value)
    double conductivity = 1.0e-3;   // k, hydraulic conductivity [m/s]
    double waterDensity = 1000.0;   // rho_w [kg/m^3]
    double gravity = 9.81;          // g [m/s^2], only to turn k into a permeability
    double rankTolerance = 1.0e-6;  // eigenvalue cut of the pseudo-inverse, relative
    // How a wall that cuts sphere A enters eqs 1-4:
    //   wallVelocity  (default) as the wall point closest to A's centre with
    //                 the velocity of the wall surface there;
    //   none          walls are not elements (only the balls). In the
    //                 triaxial runs both give the same mean pressure to ~20 %.
    enum class WallElements { wallVelocity, none };
    WallElements wallElements = WallElements::wallVelocity;
    // How the volumetric strain increment of sphere A is measured:
    //   velocityFit    eqs 1-5: trace of the least-squares velocity gradient
    //                  of A's elements times dt (the paper's scheme; exact
    //                  for an affine motion);
    //   solidFraction  from the solid fraction phi_A = Vs_A / Vin_A of the
    //                  sphere: Vs_A the ball volume inside it (A's ball plus
    //                  the lens of every intersecting ball, closed form),
    //                  Vin_A its volume on the particles' side of the walls
    //                  (sphere minus the cap cut by each wall; the cylinder
    //                  as its tangent plane); d_eps_v = ln(phi_A/phi_A,old)
    //                  (compression positive). Smooth and ~10x cheaper than
    //                  the fit, but not exact for an affine motion: a ball's
    //                  own volume does not scale, and the neighbours' lenses
    //                  depend on the fabric (a cubic lattice at spacing 1.9 r
    //                  reads 1.33 Ew eps_v, a random cloud ~0.8).
    enum class StrainMeasure { velocityFit, solidFraction };
    StrainMeasure strainMeasure = StrainMeasure::velocityFit;
    // Water balance of a closed (undrained) specimen. Neither strain measure
    // is conservative: spheres centred on balls overlap and do not tile the
    // specimen, so the sum of their volume changes is not the specimen's
    // (measured in the paper's triaxial test: the mean sphere strain is
    // 0.05-0.6 of the specimen's and can have the opposite sign when balls
    // migrate between the interior and the walls; doc/porePressure.md).
    //   none      the spheres' own increments (eqs 5-6 as written);
    //   specimen  every sphere's increment is shifted by one common amount
    //             so that their volume-weighted mean equals the specimen's
    //             volumetric strain increment (setMeanStrainIncrement, given
    //             by the coupling from the walls): the stored water then
    //             changes exactly with the specimen's volume, the local
    //             differences that drive the Darcy exchange are kept.
    enum class VolumeBalance { none, specimen };
    VolumeBalance volumeBalance = VolumeBalance::none;
    // Whose volumetric strain Ew multiplies in dP = Ew d_eps (eqs 5-6):
    //   sphere  the sphere's (skeleton's) strain, as eq 6 is written;
    //   pores   the water's: solids are rigid, so the pores lose the
    //           sphere's volume change out of a volume n V, dP = Ew d_eps_v / n
    //           (n: setPorosity, the specimen's, from the coupling). This is
    //           the water's bulk modulus acting on the water, as in the mesh
    //           coupling's storage term (n/Kf) dp/dt = -eps_v_dot. The Darcy
    //           exchange uses the same Ew/n (dP = Ew dQ/(n V), eq 9).
    enum class WaterStrain { sphere, pores };
    WaterStrain waterStrain = WaterStrain::sphere;
    // How the sphere pressures load balls and walls (eqs 6-7):
    //   paper           as written: sphere A pushes every other ball B inside
    //                   it with P_A pi r_B^2 along x_B - x_A, and a wall that
    //                   cuts it with P_A pi (R^2 - L^2). A pair of balls then
    //                   repels with (P_A + P_B)/2 pi r^2 even when P is
    //                   uniform, and the discs of neighbouring spheres
    //                   overlap (~4(1 - n) P A on a wall): a uniform pore
    //                   pressure loads the contacts, ~4x u on the walls of
    //                   the triaxial cell (doc/porePressure.md);
    //   effectiveStress each pair keeps the net force eq 6 gives it,
    //                   (P_A pi r_B^2 - P_B pi r_A^2) along x_B - x_A, shared
    //                   equally by its two balls (no mutual repulsion), and a
    //                   wall carries its area times the disc-weighted mean
    //                   pressure of the spheres that cut it (setWallAreas).
    //                   A uniform P then leaves every ball unloaded and puts
    //                   P A on every wall: Terzaghi's effective stress,
    //                   sigma' = sigma - u, is what the contacts carry.
    enum class PoreForces { paper, effectiveStress };
    PoreForces poreForces = PoreForces::paper;
    // Which balls belong to sphere A (eq 1 fit and eq 6 forces): true, those
    // that intersect it (|x_B - x_A| < R_A + r_B, the issue's "balls
    // intersecting the sphere"); false, those whose centre lies inside it
    // (with R = 2r and equal balls that is only the touching neighbours, too
    // few for a full-rank fit at coordination ~3).
    bool intersectingBalls = true;
    bool drained = true;            // false: no Darcy exchange at all
    // Steps 1-4 every couplingInterval DEM steps (1: every step, the paper).
    // In between, the balls and walls carry the pore forces of the last
    // update unchanged (held by particle id across reordering). At an update
    // the strain is that of the steps since the previous one: the velocity
    // fit uses each element's mean velocity, its displacement over that time
    // (exact for an affine motion, like the per-step fit), and the exchange
    // runs over the same time. The first update after construction only
    // takes the reference positions (no strain). Like CFDEM's coupling
    // interval: the coupling costs ~80 % of a paper-mode step.
    int couplingInterval = 1;

    void check() const;             // throws dem::Error on non-physical values
};

// "wallVelocity", "none"; parse throws dem::Error listing them.
const std::vector<std::string>& wallElementNames();
MeasurementSphereParameters::WallElements parseWallElements(const std::string& name);
// "velocityFit", "solidFraction"
const std::vector<std::string>& strainMeasureNames();
MeasurementSphereParameters::StrainMeasure parseStrainMeasure(const std::string& name);
// "sphere", "pores"
const std::vector<std::string>& waterStrainNames();
MeasurementSphereParameters::WaterStrain parseWaterStrain(const std::string& name);
// "paper", "effectiveStress"
const std::vector<std::string>& poreForceNames();
MeasurementSphereParameters::PoreForces parsePoreForces(const std::string& name);
// "none", "specimen"
const std::vector<std::string>& volumeBalanceNames();
MeasurementSphereParameters::VolumeBalance parseVolumeBalance(const std::string& name);
}
