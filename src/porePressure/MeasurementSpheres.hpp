// Paper-mode pore-pressure coupling (Okada & Ochiai 2007, "Procedure of
// numerical calculation", eqs 1-9; readings in shared/reference/NOTES.md).
//
// One measurement sphere per ball, centred on it, radius R = radiusRatio * r
// (paper: 2r). Each step (update(), called through addForces before the wall
// controllers, so the servos see total stress):
//
//  1. Elements of sphere A: the balls that intersect A (|x_B - x_A| < R_A + r_B;
//     `intersectingBalls false`: centres strictly inside A)
//     (A's own ball included) and the walls that cut A (|distance| < R).
//     A wall enters eq 1 as the point of the wall closest to A's centre, with
//     the velocity of that surface point (a wall has only its normal motion,
//     so it contributes no tangential velocity) - our reading: the paper's
//     "centroid of a wall element" is not defined for an infinite wall.
//  2. Velocity gradient B of the elements by least squares (eqs 1-4,
//     StrainRateFit.hpp; pseudo-inverse fallback when the elements do not
//     span 3D), volumetric strain increment d_eps_v = -trace(B) dt
//     (compression positive, NOTES.md), P'_A = P_A + Ew d_eps_v (eqs 5-6).
//  3. Forces from P' (eqs 6-7): every ball B != A inside A is pushed along
//     (x_B - x_A)/|x_B - x_A| with P'_A pi r_B^2; every wall cutting A at
//     distance L is pushed along -normal (away from the particles) with
//     P'_A pi (R^2 - L^2), the disc the wall cuts from the sphere (Fig 2).
//     The wall force is added to wall.force and to wall.normalForce (signed:
//     a suction pulls the wall in).
//  4. Darcy exchange (eqs 8-9) between spheres that overlap
//     (|x_A - x_B| < R_A + R_B): the volume flowing from B into A during dt
//         dQ_AB = k pi r_AB^2 (P'_B - P'_A) / (rho_w g L_AB) dt,
//     r_AB = (r_A + r_B)/2 (the paper's pi r^2 for equal balls, symmetric so
//     that dQ_BA = -dQ_AB exactly), k a hydraulic conductivity [m/s];
//     dP_A = Ew dQ_AB / V_A with V_A = 4/3 pi R_A^3. All dQ of a sub-step are
//     evaluated from the same pressures and applied to both spheres with
//     opposite signs, so sum_A V_A P_A / Ew (the stored water volume) is
//     conserved to round-off. Walls are undrained: no exchange with walls.
//     The step is sub-cycled when dt exceeds stableTimeStep().
//
// Pressures are kept by particle id (dem::IdOrder), so neighbour-list
// reordering of the particles does not scramble them.
//
// Files: MeasurementSphereParameters (parameters, names), SpherePairCandidates
// (the spheres' own linked-cell grid), MeasurementSpheres.cpp (update,
// elements, state by id), MeasurementSphereStrain.cpp (step 2),
// MeasurementSphereForces.cpp (step 3), MeasurementSphereExchange.cpp (step 4).
#pragma once

#include "dem/Particles.hpp"
#include "dem/Walls.hpp"
#include "dem/World.hpp"

#include "porePressure/MeasurementSphereExchange.hpp"
#include "porePressure/MeasurementSphereParameters.hpp"
#include "porePressure/MeasurementSphereStrain.hpp"
#include "porePressure/SpherePairCandidates.hpp"
#include "porePressure/StrainRateFit.hpp"

#include "dem/HeldById.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace porePressure
{
class MeasurementSpheres : public dem::ForceContributor
{
public:
    explicit MeasurementSpheres(const MeasurementSphereParameters& p = {});

    const MeasurementSphereParameters& parameters() const { return p_; }

    // The whole step (1-4 above) on the world's particles and walls.
    void addForces(dem::World& world) override;
    void update(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls, double dt);

    // The parts of update(), public for tests and diagnostics. Each needs
    // findElements() of the current configuration first.
    void findElements(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls);
    void addStrainPressure(const dem::Particles& particles, double dt);
    void applyForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const;
    void exchange(double dt);  // sub-cycled Darcy exchange

    // The largest dt of one explicit exchange step that cannot overshoot:
    // 1 / max_A sum_B c_AB with c_AB = Ew k pi r_AB^2 / (V_A rho_w g L_AB)
    // (Gershgorin; no pressure leaves the range of its neighbours). Infinite
    // without pairs or with drained = false.
    double stableTimeStep() const;

    // The water spring (after findElements): the largest angular frequency
    // [1/s] of a sphere's "breathing" mode, in which the balls whose force
    // the sphere sets (eq 6: B != A inside A) move radially by eps L_AB.
    // The fit of eqs 1-4 is exact for that affine motion, so tr(B) dt =
    // -3 eps and P_A rises by 3 K eps (K = waterStiffness(): Ew, or Ew/n);
    // ball B is pushed back with 3 K eps pi r_B^2. The mode's Rayleigh
    // quotient (restoring work over kinetic mass, balls of mass m_B):
    //     omega_A^2 = 3 K sum_B pi r_B^2 L_AB / sum_B m_B L_AB^2
    // i.e. per ball a spring k = 3 K pi r^2 / L (equal balls at one
    // distance L). The DEM step must resolve it like a contact spring
    // (doc/porePressure.md). 0 without pairs.
    double waterSpringFrequency(const dem::Particles& particles) const;

    // Per sphere, in the particles' current local order.
    std::size_t size() const { return P_.size(); }
    const std::vector<double>& pressure() const { return P_; }
    void setPressure(std::size_t i, double P) { P_[i] = P; }
    void setUniformPressure(double P);
    double sphereRadius(std::size_t i) const { return R_[i]; }
    double sphereVolume(std::size_t i) const;
    const std::vector<double>& volumetricStrainIncrement() const { return dEpsV_; }
    const std::vector<int>& fitRank() const { return rank_; }
    const std::vector<int>& elementCount() const { return elements_; }

    // VolumeBalance specimen: the volumetric strain increment (compression
    // positive) of the specimen since the last call, given once per step;
    // the increments add up until the next update uses them.
    void setMeanStrainIncrement(double dEpsV) { meanTarget_ += dEpsV; hasMeanTarget_ = true; }
    // WaterStrain pores: the porosity n in dP = Ew d_eps_v / n (default 1).
    void setPorosity(double n);
    // PoreForces effectiveStress: the area of each wall (world.walls order),
    // needed by applyForces for every wall that cuts a sphere.
    void setWallAreas(std::vector<double> areas) { wallAreas_ = std::move(areas); }
    // dP / d_eps_v: Ew, or Ew / n for WaterStrain pores.
    double waterStiffness() const;

    // Mean P weighted by sphere volume (the specimen's pore pressure).
    double meanPressure() const;
    // sum_A V_A P_A / Ew [m^3]: conserved by the exchange.
    double storedWaterVolume() const;
    // Sum over spheres of the volume that flowed in during the last exchange
    // (zero to round-off: every dQ enters one sphere and leaves another).
    double lastNetInflow() const { return netInflow_; }
    std::size_t pairCount() const { return nPairs_; }

private:
    // Keep P attached to particle ids across reordering and additions.
    // true when the ids (order or set) changed
    bool syncIds(const dem::Particles& particles);
    void setSphereRadii(const dem::Particles& particles);  // R_ = radiusRatio r, in the particles' order
    // couplingInterval > 1: the update of one interval, and the held forces
    void updateInterval(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls, double dt);
    void applyHeldForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const;
    // eq 1-5 fit on the given element velocities (velocityFit) over dt
    void addStrainPressure(const dem::Particles& particles, const std::vector<dem::Vec3>& velocity, double dt);
    // The parts of findElements (findPairs: the pairs in reach and their
    // elements; findCuts: the walls that cut a sphere) and of
    // addStrainPressure (velocityFit)
    void findPairs(const dem::Particles& particles);
    void findCuts(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls);
    void updateCandidates(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls);
    void startStrain(const dem::Particles& particles, const dem::Vec3* velocity);
    void addWallElements();
    void fitStrainPressure(double dt);
    void exchangeStep(double dt);
    void applyEffectiveStressForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const;

    // The pairs of this update (spheres within reach, |x_b - x_a| < R_a + R_b),
    // in the candidates' order (sorted by a, a < b): pairs_[0, nPairs_) for
    // the exchange, and elementPairs_[0, nElementPairs_) those with an element
    // (bInA or aInB) for the strain and the forces, with the offset and the
    // reciprocal distance the filter computed (no second look at positions,
    // no division). Both vectors keep the candidates' size, so that
    // findElements writes without allocating.
    struct Pair
    {
        std::uint32_t a, b;
        double c;  // k pi r_ab^2 / (rho_w g L) [m^3/(Pa s)]
    };
    struct ElementPair
    {
        std::uint32_t a, b;
        bool bInA, aInB;         // ball of one is an element of the other's sphere
        double inverseDistance;  // 1/L, L = |d| = d.norm() (the same bits)
        dem::Vec3 d;             // x_b - x_a
    };
    // Per candidate pair, what depends on the radii only (valid as long as the
    // candidates: they are rebuilt when a radius changes): the squared reach
    // (R_a + R_b)^2, the squared element distances (bInA: (R_a + r_b)^2, or
    // R_a^2 with intersectingBalls false; aInB alike) and the conductance
    // without its distance, k pi r_ab^2 / (rho_w g)
    struct Candidate
    {
        std::uint32_t a, b;
        double reach2, inA2, inB2, conductance;
    };
    void setCandidates(const dem::Particles& particles);
    // Element pair e into the accumulators of its spheres (velocities v)
    static void addElementPair(StrainRateAccumulator* acc, const ElementPair& e, const dem::Vec3* v)
    {
        if (e.bInA && e.aInB)
            StrainRateAccumulator::addPair(acc[e.a], acc[e.b], e.d, v[e.b], v[e.a]);
        else if (e.bInA)
            acc[e.a].addOffset(e.d, v[e.b]);
        else
            acc[e.b].addOffset(-e.d, v[e.a]);  // -(x_b - x_a) = x_a - x_b exactly
    }
    // The (wall, sphere) pairs that may cut (|distance| < R + skin at the
    // build of candidates_; every sphere for a wall other than a plane or a
    // cylinder), valid while the balls stay within candidates_' skin/2 and
    // no wall moves more than skin/4: a plane or a cylinder moves only
    // through its position, so a distance changes by at most the ball's
    // displacement plus the wall's.
    void buildCutCandidates(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls);
    bool cutCandidatesValid(const std::vector<std::unique_ptr<dem::Wall>>& walls) const;
    struct Cut
    {
        std::size_t sphere, wall;
        dem::WallPoint point;
        dem::Vec3 x;  // the wall's closest point to the sphere centre
    };
    // Area of the disc the wall of c cuts from its sphere (eq 7): pi (R^2 - L^2)
    double cutDisc(const Cut& c) const;

    MeasurementSphereParameters p_;
    dem::IdOrder order_;                   // the ids of the per-sphere state below
    std::vector<double> P_, R_, V_, invV_, dEpsV_;  // V_: sphere volumes of R_, invV_ = 1/V_
    double totalVolume_ = 0.0;                      // sum of V_ (in order)
    double porosity_ = 1.0;
    std::vector<double> wallAreas_;
    mutable std::vector<double> discSum_, wallForce_;  // applyForces scratch, per wall
    double meanTarget_ = 0.0;
    bool hasMeanTarget_ = false;
    void balanceVolume();
    std::vector<double> phi_;              // solidFraction: phi_A of the last step, by id like P_
    void solidFractionStrain(const dem::Particles& particles);
    std::vector<int> rank_, elements_;
    std::vector<Pair> pairs_;
    std::size_t nPairs_ = 0;
    std::vector<ElementPair> elementPairs_;
    std::size_t nElementPairs_ = 0;
    std::vector<double> conductanceSum_;       // per sphere: sum of c over its pairs
    std::vector<Candidate> candidateList_;
    std::vector<Cut> cuts_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cutCandidates_;  // (wall, sphere), sorted
    std::vector<const dem::Wall*> cutWalls_;  // the walls at their build
    std::vector<double> cutWallPositions_;
    std::vector<double> dP_;               // scratch of exchangeStep
    mutable std::vector<double> rate_;     // scratch of stableTimeStep
    std::vector<StrainRateAccumulator> acc_;  // scratch of addStrainPressure
    // couplingInterval > 1 (by id like P_): positions at the last update and
    // the pore force on each ball since; per wall its force and normalForce
    std::size_t stepsSinceUpdate_ = 0;
    bool hasReference_ = false;
    std::vector<dem::Vec3> xUpdate_, heldForce_, meanVelocity_;
    std::vector<dem::Vec3> heldWallForce_;
    std::vector<double> heldWallNormalForce_;
    std::vector<dem::Vec3> contactForce_, wallForceScratch_;  // updateInterval scratch
    std::vector<double> wallNormalScratch_;

    // Candidate pairs (rebuilt only when some ball moved more than skin/2,
    // or the particles / radii changed); pairs_ is filtered from it each step
    // (candidateList_).
    SpherePairCandidates candidates_;
    double netInflow_ = 0.0;
};
}
