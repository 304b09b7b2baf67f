#include "dem/ContactModel.hpp"
#include "dem/Error.hpp"

#include <cmath>

namespace dem
{
namespace
{
template<class Enum>
Enum fromName(const std::string& axis, const std::string& name,
              const std::vector<std::string>& valid)
{
    for (std::size_t k = 0; k < valid.size(); ++k)
        if (valid[k] == name) return static_cast<Enum>(k);
    std::ostringstream os;
    os << "unknown " << axis << " model '" << name << "'; valid " << axis << " models are:";
    for (const auto& v : valid) os << ' ' << v;
    throw Error(os.str());
}

void requireNonNegative(const std::string& where, const char* name, double value)
{
    if (!(value >= 0.0) || !std::isfinite(value))
        fail(where, ": ", name, " must be a finite non-negative number, got ", value);
}

void requireAtMost(const std::string& where, const char* name, double value, double limit, const char* unit)
{
    if (value > limit)
        fail(where, ": ", name, " ", value, " is above ", limit, " ", unit, ", the largest value accepted");
}
}

// The order of each list matches the order of its enum.
const std::vector<std::string>& normalTypeNames()
{
    static const std::vector<std::string> n{"none", "linear"};
    return n;
}
const std::vector<std::string>& dampingTypeNames()
{
    static const std::vector<std::string> n{"none", "dampingRatio", "coefficients", "massProportional"};
    return n;
}
const std::vector<std::string>& tangentialTypeNames()
{
    static const std::vector<std::string> n{"none", "linearCoulomb"};
    return n;
}
const std::vector<std::string>& rollingTypeNames()
{
    static const std::vector<std::string> n{"none", "linearSpring"};
    return n;
}

NormalType normalTypeFromName(const std::string& s) { return fromName<NormalType>("normal", s, normalTypeNames()); }
DampingType dampingTypeFromName(const std::string& s) { return fromName<DampingType>("damping", s, dampingTypeNames()); }
TangentialType tangentialTypeFromName(const std::string& s) { return fromName<TangentialType>("tangential", s, tangentialTypeNames()); }
RollingType rollingTypeFromName(const std::string& s) { return fromName<RollingType>("rolling", s, rollingTypeNames()); }

const std::string& nameOf(NormalType t) { return normalTypeNames()[static_cast<std::size_t>(t)]; }
const std::string& nameOf(DampingType t) { return dampingTypeNames()[static_cast<std::size_t>(t)]; }
const std::string& nameOf(TangentialType t) { return tangentialTypeNames()[static_cast<std::size_t>(t)]; }
const std::string& nameOf(RollingType t) { return rollingTypeNames()[static_cast<std::size_t>(t)]; }

void ContactModel::setDampingRatio(double zeta)
{
    requireNonNegative("dampingRatio", "zeta", zeta);
    damping = DampingType::dampingRatio;
    normalDashpot = {2.0*zeta*std::sqrt(kn), 0.0, 0.0};
    // eq 38: eta_s = sqrt(ks/kn) eta_n = 2 zeta sqrt(mEff ks)
    tangentialDashpot = {2.0*zeta*std::sqrt(ks), 0.0, 0.0};
}

void ContactModel::setDampingCoefficients(double etaN, double etaS)
{
    requireNonNegative("coefficients", "etaN", etaN);
    requireNonNegative("coefficients", "etaS", etaS);
    damping = DampingType::coefficients;
    normalDashpot = {0.0, 0.0, etaN};
    tangentialDashpot = {0.0, 0.0, etaS};
}

void ContactModel::setMassProportionalDamping(double gammaN, double gammaS)
{
    requireNonNegative("massProportional", "gammaN", gammaN);
    requireNonNegative("massProportional", "gammaS", gammaS);
    damping = DampingType::massProportional;
    normalDashpot = {0.0, gammaN, 0.0};
    tangentialDashpot = {0.0, gammaS, 0.0};
}

void ContactModel::setNoDamping()
{
    damping = DampingType::none;
    normalDashpot = {};
    tangentialDashpot = {};
}

void ContactModel::validate(const std::string& where) const
{
    // Upper bounds far beyond any material (steel balls of 1 m: kn ~ 1e11
    // N/m; friction: mu ~ 1): squares of forces built on 1e300 overflow.
    requireAtMost(where, "kn", kn, 1e15, "N/m");
    requireAtMost(where, "ks", ks, 1e15, "N/m");
    requireAtMost(where, "kr", kr, 1e15, "N m/rad");
    requireAtMost(where, "mu", mu, 1e6, "(1e3 is already no slip)");
    requireNonNegative(where, "kn", kn);
    if (normal == NormalType::linear && !(kn > 0.0))
        fail(where, ": the linear normal model needs kn > 0");
    requireNonNegative(where, "ks", ks);
    requireNonNegative(where, "mu", mu);
    requireNonNegative(where, "kr", kr);
    requireNonNegative(where, "etaR", etaR);
    requireNonNegative(where, "rollingLimit", rollingLimit);
    for (const auto* d : {&normalDashpot, &tangentialDashpot})
    {
        requireNonNegative(where, "damping coefficient", d->perSqrtMass);
        requireNonNegative(where, "damping coefficient", d->perMass);
        requireNonNegative(where, "damping coefficient", d->constant);
    }
}

}
