#include "dem/Walls.hpp"
#include "dem/Error.hpp"

#include <cmath>

namespace dem
{
void WallController::setState(const std::vector<double>& s)
{
    if (!s.empty()) fail("wall controller: this controller has no state, got ", s.size(), " values");
}

namespace
{
Vec3 unitOrFail(const Vec3& v, const std::string& wall, const char* what)
{
    const double len = v.norm();
    if (!(len > 0.0) || !std::isfinite(len)) fail("wall ", wall, ": ", what, " must be a non-zero finite vector");
    return v/len;
}

// Any unit vector perpendicular to a (for a point exactly on a cylinder's axis).
Vec3 anyPerpendicular(const Vec3& a)
{
    const Vec3 t = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return a.cross(t).normalized();
}
}

void ConstantRate::update(Wall& wall, double, double)
{
    wall.setRate(rate_);
}

Wall::Wall(std::string name, const ContactModel& contact)
    : name_(std::move(name)), contact_(contact)
{
    contact_.validate("wall " + name_);
}

PlaneWall::PlaneWall(std::string name, const Vec3& origin, const Vec3& normal, const ContactModel& contact)
    : Wall(std::move(name), contact), origin_(origin), normal_(unitOrFail(normal, this->name(), "normal"))
{
    if (!origin.allFinite()) fail("wall ", this->name(), ": origin must be finite");
}

WallPoint PlaneWall::closestPoint(const Vec3& x) const
{
    return {(x - origin_).dot(normal_) - position_, normal_, rate_*normal_};
}

CylinderWall::CylinderWall(std::string name, const Vec3& axisPoint, const Vec3& axisDirection,
                           double radius, Side side, const ContactModel& contact)
    : Wall(std::move(name), contact), axisPoint_(axisPoint),
      axis_(unitOrFail(axisDirection, this->name(), "axis")), side_(side)
{
    if (!(radius > 0.0) || !std::isfinite(radius))
        fail("wall ", this->name(), ": cylinder radius must be positive, got ", radius);
    position_ = radius;
}

WallPoint CylinderWall::closestPoint(const Vec3& x) const
{
    Vec3 rho = x - axisPoint_;
    rho -= rho.dot(axis_)*axis_;
    const double d = rho.norm();
    const Vec3 outward = d > 0.0 ? Vec3(rho/d) : anyPerpendicular(axis_);
    if (side_ == Side::inside) return {position_ - d, -outward, rate_*outward};
    return {d - position_, outward, rate_*outward};
}
}
