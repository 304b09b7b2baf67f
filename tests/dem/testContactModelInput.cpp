// Input checking of the contact law and the time step: run-time model names,
// parameter validation, the stability limit of the leapfrog and the critical
// time step sqrt(m/k) of every spring axis.
#include "dem/Error.hpp"
#include "dem/World.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace dem;

namespace
{
constexpr double radius = 1e-3, density = 2600.0;

// The message of the dem::Error thrown by f, or a test failure if none is.
std::string errorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const Error& e) { return e.what(); }
    catch (...) { ADD_FAILURE() << "threw something other than dem::Error"; return {}; }
    ADD_FAILURE() << "did not throw";
    return {};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

ContactModel validModel()
{
    ContactModel m;
    m.normal = NormalType::linear;
    m.kn = 1e3;
    m.tangential = TangentialType::linearCoulomb;
    m.ks = 400.0;
    m.mu = 0.5;
    m.rolling = RollingType::linearSpring;
    m.kr = 1e-4;
    m.etaR = 1e-9;
    m.rollingLimit = 0.1;
    m.setDampingRatio(0.1);
    return m;
}

double sphereMass(double r) { return density*4.0/3.0*demTest::pi*r*r*r; }
}

// ------------------------------------------------------------------ names

TEST(ContactModelInput, validNameLists)
{
    EXPECT_EQ(normalTypeNames(), (std::vector<std::string>{"none", "linear"}));
    EXPECT_EQ(dampingTypeNames(),
              (std::vector<std::string>{"none", "dampingRatio", "coefficients", "massProportional"}));
    EXPECT_EQ(tangentialTypeNames(), (std::vector<std::string>{"none", "linearCoulomb"}));
    EXPECT_EQ(rollingTypeNames(), (std::vector<std::string>{"none", "linearSpring"}));
}

// Every valid name maps to its enum and back.
TEST(ContactModelInput, namesRoundTrip)
{
    for (const auto& s : normalTypeNames()) EXPECT_EQ(nameOf(normalTypeFromName(s)), s);
    for (const auto& s : dampingTypeNames()) EXPECT_EQ(nameOf(dampingTypeFromName(s)), s);
    for (const auto& s : tangentialTypeNames()) EXPECT_EQ(nameOf(tangentialTypeFromName(s)), s);
    for (const auto& s : rollingTypeNames()) EXPECT_EQ(nameOf(rollingTypeFromName(s)), s);
    EXPECT_EQ(normalTypeFromName("linear"), NormalType::linear);
    EXPECT_EQ(dampingTypeFromName("massProportional"), DampingType::massProportional);
    EXPECT_EQ(tangentialTypeFromName("linearCoulomb"), TangentialType::linearCoulomb);
    EXPECT_EQ(rollingTypeFromName("linearSpring"), RollingType::linearSpring);
}

// An unknown name is a dem::Error that repeats the name, names the axis and
// lists every valid choice. Names are case-sensitive.
TEST(ContactModelInput, unknownNamesListValidOnes)
{
    struct Axis
    {
        const char* axis;
        std::function<void(const std::string&)> parse;
        const std::vector<std::string>& valid;
    };
    const std::vector<Axis> axes{
        {"normal", [](const std::string& s) { normalTypeFromName(s); }, normalTypeNames()},
        {"damping", [](const std::string& s) { dampingTypeFromName(s); }, dampingTypeNames()},
        {"tangential", [](const std::string& s) { tangentialTypeFromName(s); }, tangentialTypeNames()},
        {"rolling", [](const std::string& s) { rollingTypeFromName(s); }, rollingTypeNames()},
    };
    for (const auto& a : axes)
        for (const std::string bad : {"hertz", "Linear", ""})
        {
            const std::string msg = errorOf([&] { a.parse(bad); });
            EXPECT_TRUE(contains(msg, "'" + bad + "'")) << msg;
            EXPECT_TRUE(contains(msg, a.axis)) << msg;
            for (const auto& v : a.valid) EXPECT_TRUE(contains(msg, " " + v)) << v << " missing in: " << msg;
        }
}

// ------------------------------------------------------------------ validate

TEST(ContactModelInput, validModelPasses)
{
    EXPECT_NO_THROW(validModel().validate("particleContact"));
    ContactModel off;
    off.normal = NormalType::none;  // kn = 0 is fine when there is no normal spring
    EXPECT_NO_THROW(off.validate("particleContact"));
}

// Each negative, NaN or infinite parameter is refused, naming the place the
// model came from and the parameter.
TEST(ContactModelInput, badParametersNameTheirPlace)
{
    struct Param { const char* name; std::function<void(ContactModel&, double)> set; };
    const std::vector<Param> params{
        {"kn", [](ContactModel& m, double v) { m.kn = v; }},
        {"ks", [](ContactModel& m, double v) { m.ks = v; }},
        {"mu", [](ContactModel& m, double v) { m.mu = v; }},
        {"kr", [](ContactModel& m, double v) { m.kr = v; }},
        {"etaR", [](ContactModel& m, double v) { m.etaR = v; }},
        {"rollingLimit", [](ContactModel& m, double v) { m.rollingLimit = v; }},
        {"damping coefficient", [](ContactModel& m, double v) { m.normalDashpot.perSqrtMass = v; }},
        {"damping coefficient", [](ContactModel& m, double v) { m.tangentialDashpot.perSqrtMass = v; }},
        {"damping coefficient", [](ContactModel& m, double v) { m.normalDashpot.perMass = v; }},
        {"damping coefficient", [](ContactModel& m, double v) { m.tangentialDashpot.constant = v; }},
    };
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto& p : params)
        for (double bad : {-1e-3, std::nan(""), inf})
        {
            ContactModel m = validModel();
            p.set(m, bad);
            const std::string msg = errorOf([&] { m.validate("wall floor"); });
            EXPECT_TRUE(contains(msg, "wall floor")) << msg;
            EXPECT_TRUE(contains(msg, p.name)) << msg;
        }
    // a literal damping coefficient below zero: the setter refuses it, naming the entry
    ContactModel m = validModel();
    EXPECT_TRUE(contains(errorOf([&] { m.setDampingCoefficients(-0.1, 0.0); }), "etaN"));
    EXPECT_TRUE(contains(errorOf([&] { m.setDampingCoefficients(0.1, -1.0); }), "etaS"));
    EXPECT_TRUE(contains(errorOf([&] { m.setMassProportionalDamping(-0.1, 0.0); }), "gammaN"));
    EXPECT_TRUE(contains(errorOf([&] { m.setMassProportionalDamping(0.1, std::nan("")); }), "gammaS"));
    // and values far beyond any material
    m = validModel();
    m.kn = 1e300;
    EXPECT_TRUE(contains(errorOf([&] { m.validate("particleContact"); }), "kn 1e+300 is above 1e+15"));
    m = validModel();
    m.mu = 1e7;
    EXPECT_TRUE(contains(errorOf([&] { m.validate("particleContact"); }), "mu 1e+07 is above 1e+06"));
}

TEST(ContactModelInput, linearNormalNeedsStiffness)
{
    ContactModel m = validModel();
    m.kn = 0.0;
    const std::string msg = errorOf([&] { m.validate("particleContact"); });
    EXPECT_TRUE(contains(msg, "particleContact")) << msg;
    EXPECT_TRUE(contains(msg, "kn > 0")) << msg;
}

TEST(ContactModelInput, negativeDampingRatioRefused)
{
    ContactModel m = validModel();
    EXPECT_TRUE(contains(errorOf([&] { m.setDampingRatio(-0.1); }), "zeta"));
    EXPECT_TRUE(contains(errorOf([&] { m.setDampingRatio(std::nan("")); }), "zeta"));
}

// The damping setters produce the dashpot eta(mEff) of their definition:
// dampingRatio 2 zeta sqrt(mEff k) for the normal and sqrt(ks/kn) times it for
// the tangential (eq 38); exact arithmetic up to rounding (1e-14).
TEST(ContactModelInput, dampingSettersGiveTheirDashpot)
{
    ContactModel m = validModel();
    const double zeta = 0.2, mEff = 3e-6;
    m.setDampingRatio(zeta);
    EXPECT_NEAR(dashpot(m.normalDashpot, mEff)/(2.0*zeta*std::sqrt(mEff*m.kn)), 1.0, 1e-14);
    EXPECT_NEAR(dashpot(m.tangentialDashpot, mEff)/(2.0*zeta*std::sqrt(mEff*m.ks)), 1.0, 1e-14);
    m.setMassProportionalDamping(5.0, 2.0);
    EXPECT_NEAR(dashpot(m.normalDashpot, mEff)/(5.0*mEff), 1.0, 1e-14);
    EXPECT_NEAR(dashpot(m.tangentialDashpot, mEff)/(2.0*mEff), 1.0, 1e-14);
    m.setDampingCoefficients(0.7, 0.3);
    EXPECT_EQ(dashpot(m.normalDashpot, mEff), 0.7);
    EXPECT_EQ(dashpot(m.tangentialDashpot, mEff), 0.3);
    m.setNoDamping();
    EXPECT_EQ(dashpot(m.normalDashpot, mEff), 0.0);
    EXPECT_EQ(dashpot(m.tangentialDashpot, mEff), 0.0);
}

// A wall checks its contact law when it is built, naming itself.
TEST(ContactModelInput, wallValidatesItsModel)
{
    ContactModel m = validModel();
    m.mu = -0.2;
    World w;
    const std::string msg = errorOf([&] { w.addWall<PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), m); });
    EXPECT_TRUE(contains(msg, "wall floor")) << msg;
    EXPECT_TRUE(contains(msg, "mu")) << msg;
}

// ------------------------------------------------------------------ time step

// Normal spring only: sqrt(m_min/kn), the inverse angular frequency of one
// sphere on one spring (1e-12: only rounding).
TEST(ContactModelInput, criticalTimeStepNormalOnly)
{
    World w;
    EXPECT_TRUE(std::isinf(w.criticalTimeStep()));  // no particles: no limit
    w.particleContact.kn = 1e3;
    w.particles.add(Vec3::Zero(), radius, density);
    w.particles.add(Vec3(1.0, 0.0, 0.0), 0.8*radius, density);  // the lighter one counts
    const double m = sphereMass(0.8*radius);
    EXPECT_NEAR(w.criticalTimeStep()/std::sqrt(m/1e3), 1.0, 1e-12);
}

// Each spring axis has its own limit and the smallest wins: tangential
// sqrt(m/(3.5 ks)) (translation and rotation of a solid sphere, 1/m + r^2/I =
// 3.5/m), rolling sqrt(I/kr); a stiffer wall counts too. 1e-12 as above.
TEST(ContactModelInput, criticalTimeStepAllAxes)
{
    World w;
    w.particles.add(Vec3::Zero(), radius, density);
    const double m = sphereMass(radius), I = 0.4*m*radius*radius;
    ContactModel& c = w.particleContact;
    c.kn = 1e3;
    c.tangential = TangentialType::linearCoulomb;
    c.ks = 1e3;  // 3.5 ks > kn: the tangential limit is smaller
    EXPECT_NEAR(w.criticalTimeStep()/std::sqrt(m/(3.5*1e3)), 1.0, 1e-12);
    c.rolling = RollingType::linearSpring;
    c.kr = 1e-2;  // sqrt(I/kr) = 2.1e-5 s < sqrt(m/(3.5 ks)) = 5.6e-5 s
    ASSERT_LT(std::sqrt(I/1e-2), std::sqrt(m/(3.5*1e3)));
    EXPECT_NEAR(w.criticalTimeStep()/std::sqrt(I/1e-2), 1.0, 1e-12);
    // tangential type 'none' ignores ks; rolling type 'none' ignores kr
    c.tangential = TangentialType::none;
    c.rolling = RollingType::none;
    EXPECT_NEAR(w.criticalTimeStep()/std::sqrt(m/1e3), 1.0, 1e-12);
    // a wall with a stiffer normal spring sets the limit
    ContactModel stiff;
    stiff.kn = 1e5;
    w.addWall<PlaneWall>("floor", Vec3(0.0, 0.0, -1.0), Vec3::UnitZ(), stiff);
    EXPECT_NEAR(w.criticalTimeStep()/std::sqrt(m/1e5), 1.0, 1e-12);
}

// The rolling dashpot counts like the normal one: with damping ratio
// zeta_r = etaR/(2 sqrt(I_eff kr)) (I_eff = I/2 between two balls) the limit
// is sqrt(I/kr)(sqrt(1 + zeta_r^2) - zeta_r); a dashpot without a spring
// limits the step to I_eff/etaR. (Before, a rolling dashpot not scaled down
// with 5 mm balls passed the check and blew the specimen up.)
TEST(ContactModelInput, criticalTimeStepRollingDashpot)
{
    World w;
    w.particles.add(Vec3::Zero(), radius, density);
    const double m = sphereMass(radius), I = 0.4*m*radius*radius;
    ContactModel& c = w.particleContact;
    c.kn = 1e3;
    c.rolling = RollingType::linearSpring;
    c.kr = 1e-2;
    const double zetaR = 0.8;
    c.etaR = zetaR*2.0*std::sqrt(0.5*I*c.kr);
    EXPECT_NEAR(w.criticalTimeStep()/(std::sqrt(I/1e-2)*(std::sqrt(1.0 + zetaR*zetaR) - zetaR)), 1.0, 1e-12);
    c.kr = 0.0;
    c.etaR = 1e-6;
    ASSERT_LT(0.5*I/1e-6, std::sqrt(m/1e3));
    EXPECT_NEAR(w.criticalTimeStep()/(0.5*I/1e-6), 1.0, 1e-12);
}

// A time step above 0.5 sqrt(m/k) is refused with a message that states the
// limit; forcing it is allowed; at or below the limit it is accepted.
TEST(ContactModelInput, timeStepLimit)
{
    World w;
    w.particleContact.kn = 1e3;
    w.particles.add(Vec3::Zero(), radius, density);
    const double limit = World::maxTimeStepFactor*w.criticalTimeStep();
    EXPECT_NEAR(limit/(0.5*std::sqrt(sphereMass(radius)/1e3)), 1.0, 1e-12);

    const std::string msg = errorOf([&] { w.setTimeStep(1.01*limit); });
    std::ostringstream limitText;
    limitText << limit;  // as the library prints it
    EXPECT_TRUE(contains(msg, limitText.str())) << msg << " does not state " << limitText.str();
    EXPECT_TRUE(contains(msg, "stability limit")) << msg;
    EXPECT_EQ(w.timeStep(), 0.0);  // unchanged

    EXPECT_NO_THROW(w.setTimeStep(1.01*limit, true));
    EXPECT_EQ(w.timeStep(), 1.01*limit);
    EXPECT_NO_THROW(w.setTimeStep(limit));
    EXPECT_EQ(w.timeStep(), limit);
    EXPECT_NO_THROW(w.setTimeStep(0.99*limit));

    // non-positive or non-finite steps are refused even when forced
    for (double bad : {0.0, -1e-6, std::nan(""), std::numeric_limits<double>::infinity()})
        EXPECT_TRUE(contains(errorOf([&] { w.setTimeStep(bad, true); }), "time step")) << bad;
}

TEST(ContactModelInput, stepNeedsATimeStep)
{
    World w;
    w.particles.add(Vec3::Zero(), radius, density);
    w.particleContact.kn = 1e3;
    EXPECT_TRUE(contains(errorOf([&] { w.step(); }), "time step"));
}
