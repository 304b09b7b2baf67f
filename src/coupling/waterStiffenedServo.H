/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::undrainedWalls, Foam::poroDem::undrainedWallServo

Description
    meshDarcy's wall control with the pore water in it (issue 18).

    The walls of the cell enclose one body of water. A wall displacement x_l
    (compressive, > 0 into the specimen) of area A_l changes the pore
    pressure of a closed specimen by kappa A_l x_l, kappa = w Kf/Vvoid, and
    the wall's own contact stress by c_l x_l, c_l = max(contacts, 1)
    (kn + eta/dt)/A_l (lab::StressServo's one-step contact stiffness). Each
    DEM step, for the stress-controlled walls j (their StressServo: target,
    alpha) together, undrainedWalls solves the linear model

        c_j x_j + kappa (sum_servo A_l x_l + D) = -alpha_j e_j

    e_j = measured - target (the wall's TOTAL stress: contacts plus the
    fluid's load on it), D = sum over the other walls (plates at a constant
    rate) of A_l x_l this step. The kappa D term is the feedforward: with a
    stiff water and few contacts the cylinder then keeps the water's volume
    against the plates exactly (dR = -R dH/(2H) when c << kappa A, as
    lab::ConstantVolumeRadius), weighted by kappa A/(c + kappa A) otherwise;
    the rest is a Newton step on the stress error with the combined
    stiffness (not the contact servo's rate scaled towards zero). Several
    servos (an isotropic loading stage) are solved together: the water
    takes the common part of their errors, the contacts the differences
    (the matrix diag(c) + kappa 1 A^T, Gaussian elimination).

    The feedback's water is not all of it: within one DEM step the pressure
    equalises only over l = sqrt(c_v dt), so a wall moving on its own (the
    differences between the servos) compresses the water of the layer next
    to it as well. setLocalKappa gives that stiffness, localKappa(A_j, dt, kappa)
    >= kappa (the coupling: w Kf/min(Vvoid, n A_j max(l, h)), h the cell
    size), and the feedback solves

        (c_j + lambda_j) x_j + kappa sum_l A_l x_l = -alpha_j e_j,
        lambda_j = (localKappa(A_j, dt) - kappa) A_j

    while the feedforward keeps (c, kappa): the plates' volume reaches every
    cell through the mesh's stretch. Measured on skemptonB's loose specimen
    (doc/meshDarcy.md, "Real water"): a top plate on 2 contacts (c 9e9 Pa/m)
    met ~5e10 Pa/m in a step of 5e-6 s and the former model (lambda 0)
    oscillated at period 2; with lambda 7e10 Pa/m the step converges.
    Unset (the unit tests' analytic cells), or lambda = 0 on every servo
    (the whole water within reach: the real-water shear's cylinder): the
    former single solve, bit for bit.

    w (the water's weight, from the coupling) is 1 for a closed specimen
    (every patch of p zeroGradient) and T/(T + dt) with a drained patch, T
    the water's drainage time (doc/meshDarcy.md); kappa = 0 gives back the
    StressServo, bit for bit.

    undrainedWallServo is the controller of one stress-controlled wall: its
    StressServo's own update keeps its error and integral action (its base
    rate, scaled by the contacts' share c/(c + kappa A_servo), is added to
    the solved rate), the rate is clamped at the servo's maxRate. The
    restart state is the inner servo's.

    No OpenFOAM type: tests/coupling/testWaterStiffenedServo.

SourceFiles
    waterStiffenedServo.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_waterStiffenedServo_H
#define poroDem_waterStiffenedServo_H

#include "laboratory/Servo.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace Foam
{
namespace poroDem
{

class undrainedWalls
{
public:

    //- kappa(): the water's stiffness per volume [Pa/m3], w Kf/Vvoid now
    //  (0: no water)
    explicit undrainedWalls(std::function<double()> kappa);

    //- A stress-controlled wall (the servo measures its stress and holds
    //  its target); returns its index for compression()
    std::size_t addServo(const dem::Wall& wall, const lab::StressServo& servo);

    //- A wall moved by its own controller (a plate at a constant rate):
    //  inward +1 if a positive rate compresses, its area [m2]. Its rate of
    //  this step counts if it comes before the servos in world.walls.
    void addMovingWall(const dem::Wall& wall, double inward, std::function<double()> area);

    //- localKappa(A, dt, kappa): the water's stiffness per volume [Pa/m3]
    //  that a wall of area A moving alone meets within a step dt (the water
    //  of the layer it drains over in dt: >= kappa, the whole water's of
    //  this step, passed in so that it is evaluated once a step); the
    //  feedback of each servo then takes (localKappa - kappa) A besides its
    //  contacts. Unset: kappa (the water equalises within the step)
    void setLocalKappa(std::function<double(double, double, double)> localKappa);

    //- The local water's stiffness (localKappa - kappa) A of servo i this
    //  step [Pa/m]
    double localStiffness(std::size_t i) const { return servos_[i].local; }

    //- The compressive displacement [m] of servo i this step (all servos
    //  solved at the first call of a step)
    double compression(std::size_t i, double time, double dt);

    //- The contacts' share c_i/(c_i + kappa A_servo) of servo i this step
    double contactShare(std::size_t i) const { return servos_[i].share; }

    //- kappa now [Pa/m3]
    double kappa() const { return kappa_(); }

private:

    struct servoWall
    {
        const dem::Wall* wall;
        const lab::StressServo* servo;
        double x = 0, share = 1, local = 0;
    };
    struct movingWall
    {
        const dem::Wall* wall;
        double inward;
        std::function<double()> area;
    };

    std::function<double()> kappa_;
    std::function<double(double, double, double)> localKappa_;
    std::vector<servoWall> servos_;
    std::vector<movingWall> moving_;
    double solvedTime_, solvedDt_;

    void solve(double dt);
};


class undrainedWallServo
:
    public dem::WallController
{
    std::shared_ptr<undrainedWalls> walls_;
    std::shared_ptr<lab::StressServo> servo_;
    std::size_t index_;

public:

    //- The controller of wall (servo: its stress servo), registered in walls
    undrainedWallServo
    (
        std::shared_ptr<undrainedWalls> walls,
        std::shared_ptr<lab::StressServo> servo,
        const dem::Wall& wall
    );

    const lab::StressServo& servo() const { return *servo_; }

    void update(dem::Wall& wall, double time, double dt) override;

    std::vector<double> state() const override { return servo_->state(); }
    void setState(const std::vector<double>& s) override { servo_->setState(s); }
};

} // End namespace poroDem
} // End namespace Foam

#endif
