#include "laboratory/Coupling.hpp"
#include "laboratory/Servo.hpp"
#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

namespace lab
{
void PorePressureCoupling::resumeShearing(TriaxialCell&, double, const RestartState&)
{
    dem::fail("couplingModel ", type(), " cannot continue a shearing stage from a restart (its state is not "
              "written yet); restart from a time before shearing started");
}

std::shared_ptr<dem::WallController> PorePressureCoupling::radialStressServo(TriaxialCell& cell,
                                                                           double target) const
{
    const TriaxialCell* c = &cell;
    const CylinderServoGains gains;
    auto servo = std::make_shared<StressServo>(
        [c] { return c->radialStress(); },
        [c] { return 2.0*dem::pi*c->radius()*c->height(); },
        -1.0, target, gains.alpha, gains.maxRate);  // -1: a positive dR/dt expands the specimen
    servo->setContactMass(maxParticleMass(cell.world()));
    servo->setIntegralSteps(gains.integralSteps);
    return servo;
}

void ConstantVolumeCoupling::startShearing(TriaxialCell&, double confiningStress)
{
    confiningStress_ = confiningStress;
    started_ = true;
}

std::shared_ptr<dem::WallController> ConstantVolumeCoupling::radialController(TriaxialCell& cell,
                                                                             double confiningStress)
{
    confiningStress_ = confiningStress;
    started_ = true;
    return std::make_shared<ConstantVolumeRadius>(cell);
}

double ConstantVolumeCoupling::porePressure(const TriaxialCell& cell) const
{
    return started_ ? confiningStress_ - cell.radialStress() : 0.0;
}
}
