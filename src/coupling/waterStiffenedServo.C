#include "waterStiffenedServo.H"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace Foam
{
namespace poroDem
{

undrainedWalls::undrainedWalls(std::function<double()> kappa)
:
    kappa_(std::move(kappa)),
    solvedTime_(std::numeric_limits<double>::quiet_NaN()),
    solvedDt_(std::numeric_limits<double>::quiet_NaN())
{
    if (!kappa_) dem::fail("undrainedWalls: the water stiffness function must be set");
}


std::size_t undrainedWalls::addServo(const dem::Wall& wall, const lab::StressServo& servo)
{
    servos_.push_back(servoWall{&wall, &servo});
    return servos_.size() - 1;
}


void undrainedWalls::addMovingWall(const dem::Wall& wall, const double inward, std::function<double()> area)
{
    if (inward != 1.0 && inward != -1.0) dem::fail("undrainedWalls: inward must be +1 or -1, got ", inward);
    moving_.push_back(movingWall{&wall, inward, std::move(area)});
}


double undrainedWalls::compression(const std::size_t i, const double time, const double dt)
{
    if (!(time == solvedTime_ && dt == solvedDt_))
    {
        solve(dt);
        solvedTime_ = time;
        solvedDt_ = dt;
    }
    return servos_[i].x;
}


void undrainedWalls::setLocalKappa(std::function<double(double, double, double)> localKappa)
{
    localKappa_ = std::move(localKappa);
}


namespace
{
// (diag(c) + kappa 1 A^T) x = r: Sherman-Morrison, diag(c) > 0
//   x = r/c - (kappa sum_l A_l r_l/c_l)/(1 + kappa sum_l A_l/c_l) / c
void shermanMorrison
(
    const std::vector<double>& c, const std::vector<double>& A, const std::vector<double>& r,
    const double kappa, std::vector<double>& x
)
{
    double num = 0, den = 1;
    for (std::size_t j = 0; j < c.size(); ++j)
    {
        num += kappa*A[j]*r[j]/c[j];
        den += kappa*A[j]/c[j];
    }
    const double common = num/den;
    for (std::size_t j = 0; j < c.size(); ++j) x[j] = (r[j] - common)/c[j];
}
}


void undrainedWalls::solve(const double dt)
{
    const std::size_t m = servos_.size();
    const double kappa = std::max(kappa_(), 0.0);
    if (!std::isfinite(kappa)) dem::fail("undrainedWalls: the water stiffness is not finite: ", kappa);

    // The volume the other walls take from the water this step [m3]
    double D = 0;
    for (const movingWall& w : moving_) D += w.inward*w.wall->rate()*dt*w.area();

    std::vector<double> A(m), c(m), cl(m), rff(m), rfb(m), xff(m), xfb(m);
    double Aservo = 0;
    for (std::size_t j = 0; j < m; ++j)
    {
        const servoWall& s = servos_[j];
        A[j] = s.servo->area();
        Aservo += A[j];
        c[j] = double(std::max<std::size_t>(s.wall->contacts, 1))*s.servo->contactStiffness(*s.wall, dt)/A[j];
        // The water a wall compresses on its own within one step: that of
        // the layer it drains over, not all of it (the feedback's stiffness)
        const double lk = localKappa_ && kappa > 0 ? localKappa_(A[j], dt, kappa) : 0.0;
        if (!std::isfinite(lk)) dem::fail("undrainedWalls: the local water stiffness is not finite: ", lk);
        servos_[j].local = std::max(lk - kappa, 0.0)*A[j];
        cl[j] = c[j] + servos_[j].local;
        rff[j] = -kappa*D;
        rfb[j] = -s.servo->alpha()*(s.servo->measuredStress() - s.servo->target());
    }
    for (std::size_t j = 0; j < m; ++j) servos_[j].share = c[j]/(cl[j] + kappa*Aservo);

    // The feedforward (the plates' volume: the mesh stretch spreads it over
    // every cell, the whole water takes it) on the contacts and the water;
    // the feedback (the errors) with each wall's local water added
    // (no local water anywhere: one solve, bit for bit the former control)
    bool local = false;
    for (std::size_t j = 0; j < m; ++j) local = local || servos_[j].local > 0;
    if (!local)
    {
        for (std::size_t j = 0; j < m; ++j) rff[j] += rfb[j];
        shermanMorrison(c, A, rff, kappa, xff);
        for (std::size_t j = 0; j < m; ++j) servos_[j].x = xff[j];
        return;
    }
    shermanMorrison(c, A, rff, kappa, xff);
    shermanMorrison(cl, A, rfb, kappa, xfb);
    for (std::size_t j = 0; j < m; ++j) servos_[j].x = xff[j] + xfb[j];
}


undrainedWallServo::undrainedWallServo
(
    std::shared_ptr<undrainedWalls> walls,
    std::shared_ptr<lab::StressServo> servo,
    const dem::Wall& wall
)
:
    walls_(std::move(walls)),
    servo_(std::move(servo))
{
    if (!walls_ || !servo_) dem::fail("undrainedWallServo: the walls and the servo must be set");
    index_ = walls_->addServo(wall, *servo_);
}


void undrainedWallServo::update(dem::Wall& wall, const double time, const double dt)
{
    // The servo's own update: its error (the stages' convergence checks)
    // and integral action; its rate is replaced below unless there is no
    // water (kappa 0: the StressServo as it is)
    servo_->update(wall, time, dt);
    if (!(walls_->kappa() > 0)) return;
    const double x = walls_->compression(index_, time, dt);
    const double rate =
        servo_->inward()*x/dt + walls_->contactShare(index_)*servo_->baseRate();
    wall.setRate(std::clamp(rate, -servo_->maxRate(), servo_->maxRate()));
}

} // End namespace poroDem
} // End namespace Foam
