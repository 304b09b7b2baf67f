#include "laboratory/Coupling.hpp"
#include "laboratory/MeasurementSphereCoupling.hpp"
#include "laboratory/Servo.hpp"
#include "dem/Error.hpp"

#include <sstream>

namespace lab
{
void PorePressureCoupling::startUndrainedLoading(TriaxialCell&)
{
    dem::fail("couplingModel ", type(), " cannot couple an undrained isotropic loading stage"
              " (isotropicConsolidation with drained no): use meshDarcy");
}

void PorePressureCoupling::resumeUndrainedLoading(TriaxialCell&)
{
    dem::fail("couplingModel ", type(), " cannot continue an undrained isotropic loading stage from a restart"
              " (its fluid state is not written); restart from a time before this stage");
}

namespace
{
constexpr double pi = 3.14159265358979323846;

// Dry or drained: no fluid; the cylinder holds the radial stress.
class DrainedCoupling : public PorePressureCoupling
{
public:
    const char* type() const override { return "none"; }

    void startShearing(TriaxialCell&, double) override {}
    void resumeShearing(TriaxialCell&, double, const RestartState&) override {}

    std::shared_ptr<dem::WallController> radialController(TriaxialCell& cell, double confiningStress) override
    {
        return radialStressServo(cell, confiningStress);
    }

    double porePressure(const TriaxialCell&) const override { return 0.0; }
};

// Undrained by constant volume (Ng & Dobry 1994): u = sigma3 - sigma3'.
class ConstantVolumeCoupling : public PorePressureCoupling
{
public:
    const char* type() const override { return "constantVolume"; }

    void startShearing(TriaxialCell&, double confiningStress) override
    {
        confiningStress_ = confiningStress;
        started_ = true;
    }
    // No state besides the confining stress (the volume is the controller's).
    void resumeShearing(TriaxialCell& cell, double confiningStress, const RestartState&) override
    {
        startShearing(cell, confiningStress);
    }

    std::shared_ptr<dem::WallController> radialController(TriaxialCell& cell, double confiningStress) override
    {
        confiningStress_ = confiningStress;
        started_ = true;
        return std::make_shared<ConstantVolumeRadius>(cell);
    }

    // Before shearing starts there is no excess pore pressure.
    double porePressure(const TriaxialCell& cell) const override
    {
        return started_ ? confiningStress_ - cell.radialStress() : 0.0;
    }

    bool wallStressesAreTotal() const override { return false; }

private:
    double confiningStress_ = 0.0;
    bool started_ = false;
};
}

void PorePressureCoupling::resumeShearing(TriaxialCell&, double, const RestartState&)
{
    dem::fail("couplingModel ", type(), " cannot continue a shearing stage from a restart (its state is not "
              "written yet); restart from a time before shearing started");
}

std::shared_ptr<dem::WallController> PorePressureCoupling::radialStressServo(TriaxialCell& cell,
                                                                           double target) const
{
    const TriaxialCell* c = &cell;
    auto servo = std::make_shared<StressServo>(
        [c] { return c->radialStress(); },
        [c] { return 2.0*pi*c->radius()*c->height(); },
        -1.0, target, servoAlpha, servoMaxRate);  // -1: a positive dR/dt expands the specimen
    servo->setContactMass(maxParticleMass(cell.world()));
    servo->setIntegralSteps(servoIntegralSteps);
    return servo;
}

const std::vector<std::string>& couplingModelNames()
{
    static const std::vector<std::string> names{"none", "constantVolume", "measurementSphere"};
    return names;
}

std::unique_ptr<PorePressureCoupling> makeCoupling(const std::string& name)
{
    return makeCoupling(name, CouplingParameters{});
}

std::unique_ptr<PorePressureCoupling> makeCoupling(const std::string& name, const CouplingParameters& parameters)
{
    if (name == "measurementSphere")
        return std::make_unique<MeasurementSphereCoupling>(parameters.measurementSphere);
    if (name == "none") return std::make_unique<DrainedCoupling>();
    if (name == "constantVolume") return std::make_unique<ConstantVolumeCoupling>();
    std::ostringstream os;
    os << "unknown couplingModel '" << name << "'; valid couplingModel names are:";
    for (const auto& n : couplingModelNames()) os << ' ' << n;
    throw dem::Error(os.str());
}
}
