#include "waterStiffenedServo.H"

#include <algorithm>
#include <cmath>
#include <utility>

namespace Foam
{
namespace poroDem
{

namespace
{
constexpr double twoPi = 2*M_PI;        // constant::mathematical::twoPi
constexpr double vSmall = 1.0e-300;                 // VSMALL (double)

double cylinderArea(const lab::TriaxialCell& cell) { return twoPi*cell.radius()*cell.height(); }
}


waterStiffenedServo::waterStiffenedServo
(
    std::shared_ptr<lab::StressServo> servo,
    const lab::TriaxialCell& cell,
    const double Kf,
    std::function<double()> voidVolume
)
:
    servo_(std::move(servo)),
    cell_(cell),
    Kf_(Kf),
    voidVolume_(std::move(voidVolume))
{}


double waterStiffenedServo::waterStiffness() const
{
    const double V = voidVolume_();
    return Kf_*cylinderArea(cell_)/(V > vSmall ? V : vSmall);
}


void waterStiffenedServo::update(dem::Wall& wall, const double time, const double dt)
{
    servo_->update(wall, time, dt);
    const double A = cylinderArea(cell_);
    const double kContacts =
        double(std::max<std::size_t>(wall.contacts, 1))*servo_->contactStiffness(wall, dt)/A;
    const double kWater = waterStiffness();
    wall.setRate(wall.rate()*kContacts/(kContacts + kWater));
}

} // End namespace poroDem
} // End namespace Foam
