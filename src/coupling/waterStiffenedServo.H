/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::waterStiffenedServo

Description
    meshDarcy's cylinder servo with the water in its gain. lab::StressServo
    takes the wall's contacts as the only springs: dsigma/dx = contacts k/A.
    The closed water adds Kf A/Vvoid (the void volume the wall sweeps),
    which with the real Kf = 2.1e9 Pa is several times the contacts' and
    makes the servo overshoot; its rate is scaled by
    k_contacts/(k_contacts + k_water). The restart state is the inner
    servo's.

    No OpenFOAM type: tests/coupling/testWaterStiffenedServo.

SourceFiles
    waterStiffenedServo.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_waterStiffenedServo_H
#define poroDem_waterStiffenedServo_H

#include "laboratory/Servo.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace Foam
{
namespace poroDem
{

class waterStiffenedServo
:
    public dem::WallController
{
    std::shared_ptr<lab::StressServo> servo_;
    const lab::TriaxialCell& cell_;
    double Kf_;
    std::function<double()> voidVolume_;

public:

    //- The servo of the cylinder of cell, the water's bulk modulus Kf [Pa]
    //  and its void volume now [m3]
    waterStiffenedServo
    (
        std::shared_ptr<lab::StressServo> servo,
        const lab::TriaxialCell& cell,
        double Kf,
        std::function<double()> voidVolume
    );

    //- The water's stiffness on the cylinder [Pa/m]: Kf A/Vvoid
    double waterStiffness() const;

    void update(dem::Wall& wall, double time, double dt) override;

    std::vector<double> state() const override { return servo_->state(); }
    void setState(const std::vector<double>& s) override { servo_->setState(s); }
};

} // End namespace poroDem
} // End namespace Foam

#endif
