// Rigid walls: infinite planes and infinite cylinders. Each wall has one
// degree of freedom (a plane's offset along its normal, a cylinder's radius)
// whose rate is prescribed or set every step by a WallController (servo
// control lives in the laboratory layer). Each wall has its own contact law
// and reports the force it receives from the particles.
#pragma once

#include "dem/ContactModel.hpp"
#include "dem/Vec3.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dem
{
class Wall;

// Sets a wall's rate each step, after the contact forces are known.
class WallController
{
public:
    virtual ~WallController() = default;
    virtual void update(Wall& wall, double time, double dt) = 0;
    // Restart: the controller's internal state (integral terms, reference
    // volumes), empty if it has none; setState takes what state() gave.
    virtual std::vector<double> state() const { return {}; }
    virtual void setState(const std::vector<double>& s);
};

// The wall's rate follows a constant value (the prescribed-motion case).
class ConstantRate : public WallController
{
public:
    explicit ConstantRate(double rate) : rate_(rate) {}
    void update(Wall& wall, double time, double dt) override;

private:
    double rate_;
};

// The wall surface point closest to a sphere centre.
struct WallPoint
{
    double distance;  // centre to surface, > 0 on the particles' side
    Vec3 normal;      // unit, from the surface towards the particles' side
    Vec3 velocity;    // velocity of the surface point
};

class Wall
{
public:
    Wall(std::string name, const ContactModel& contact);
    virtual ~Wall() = default;

    virtual const char* type() const = 0;
    virtual WallPoint closestPoint(const Vec3& x) const = 0;

    // The wall's degree of freedom (plane offset or cylinder radius) and its rate.
    double position() const { return position_; }
    double rate() const { return rate_; }
    void setRate(double r) { rate_ = r; }
    void setPosition(double p) { position_ = p; }
    void advance(double dt) { position_ += rate_*dt; }

    const std::string& name() const { return name_; }
    const ContactModel& contact() const { return contact_; }
    // A loading stage may change the law (rolling on or off, lab::StageRolling).
    void setContact(const ContactModel& c) { contact_ = c; }

    void setController(std::shared_ptr<WallController> c) { controller_ = std::move(c); }
    WallController* controller() const { return controller_.get(); }

    // What the particles exerted on the wall during the last force evaluation:
    // the total force and the sum of the compressive normal components.
    // `contacts` counts the touching particles (servo gains use it).
    // externalNormalForce: the part of normalForce that a force contributor
    // added besides the contacts (the pore water's load on the wall).
    Vec3 force = Vec3::Zero();
    double normalForce = 0.0;
    double externalNormalForce = 0.0;
    std::size_t contacts = 0;
    void resetForces() { force.setZero(); normalForce = 0.0; externalNormalForce = 0.0; contacts = 0; }
    double contactNormalForce() const { return normalForce - externalNormalForce; }

protected:
    double position_ = 0.0;
    double rate_ = 0.0;

private:
    std::string name_;
    ContactModel contact_;
    std::shared_ptr<WallController> controller_;
};

// Plane through origin + position*normal; the particles live on the side the
// normal points to. Moves along its normal.
class PlaneWall : public Wall
{
public:
    PlaneWall(std::string name, const Vec3& origin, const Vec3& normal, const ContactModel& contact);

    const char* type() const override { return "plane"; }
    WallPoint closestPoint(const Vec3& x) const override;

    const Vec3& normal() const { return normal_; }
    Vec3 point() const { return origin_ + position_*normal_; }

private:
    Vec3 origin_;
    Vec3 normal_;
};

// Infinite cylinder of radius `position` about an axis; particles inside it
// (a triaxial cell) or outside it (a pile, a pipe's outer surface).
class CylinderWall : public Wall
{
public:
    enum class Side { inside, outside };

    CylinderWall(std::string name, const Vec3& axisPoint, const Vec3& axisDirection,
                 double radius, Side side, const ContactModel& contact);

    const char* type() const override { return "cylinder"; }
    WallPoint closestPoint(const Vec3& x) const override;

    double radius() const { return position_; }
    const Vec3& axisPoint() const { return axisPoint_; }
    const Vec3& axis() const { return axis_; }
    Side side() const { return side_; }

private:
    Vec3 axisPoint_;
    Vec3 axis_;
    Side side_;
};
}
