// Contact law of the DEM core as independent axes, each with a `none` option
// (the LAMMPS GRANULAR idea): normal, damping, tangential, rolling.
//
//   normal     none | linear          Kn on the overlap (eqs 14-15), no tension
//   damping    none | dampingRatio    eta = 2 zeta sqrt(mEff K)       (eqs 35, 38)
//                   | coefficients    literal eta_n, eta_s            (Table 1)
//                   | massProportional eta = gamma*mEff  (LIGGGHTS hooke/stiffness)
//   tangential none | linearCoulomb   incremental spring ks, rotated into the
//                                     current tangent plane (eqs 18-25),
//                                     Coulomb limit mu*|Fn| (eq 26 dashpot)
//   rolling    none | linearSpring    Kr on the accumulated relative rotation of
//                                     the two bodies + dashpot eta_r (eqs 27-28,
//                                     Iwashita & Oda reading, NOTES.md),
//                                     optional limit |M| <= mu_r*Reff*Fn
//
// The axes are plain data; ContactKernel.hpp resolves them into one inline
// function, specialised once per run on which axes are active.
#pragma once

#include <string>
#include <vector>

namespace dem
{

// A dashpot coefficient as a function of the contact's effective mass:
// eta(mEff) = perSqrtMass*sqrt(mEff) + perMass*mEff + constant.
// Every damping option of the damping axis is one choice of the three numbers.
struct DashpotCoefficient
{
    double perSqrtMass = 0.0;
    double perMass = 0.0;
    double constant = 0.0;

    bool isZero() const { return perSqrtMass == 0.0 && perMass == 0.0 && constant == 0.0; }
};

enum class NormalType { none, linear };
enum class DampingType { none, dampingRatio, coefficients, massProportional };
enum class TangentialType { none, linearCoulomb };
enum class RollingType { none, linearSpring };

struct ContactModel
{
    NormalType normal = NormalType::linear;
    double kn = 0.0;

    DampingType damping = DampingType::none;
    DashpotCoefficient normalDashpot, tangentialDashpot;

    TangentialType tangential = TangentialType::none;
    double ks = 0.0;
    double mu = 0.0;

    RollingType rolling = RollingType::none;
    double kr = 0.0;
    double etaR = 0.0;
    double rollingLimit = 0.0;  // mu_r; 0 means no plastic limit

    // Damping axis setters; they need kn and ks to be set first.
    // eta_n = 2 zeta sqrt(mEff kn); eta_s = sqrt(ks/kn) eta_n (eq 38).
    void setDampingRatio(double zeta);
    void setDampingCoefficients(double etaN, double etaS);
    void setMassProportionalDamping(double gammaN, double gammaS);
    void setNoDamping();

    bool hasTangential() const { return tangential != TangentialType::none && ks > 0.0; }
    bool hasRolling() const { return rolling != RollingType::none; }

    // Throws dem::Error naming `where` if a parameter is negative or missing.
    void validate(const std::string& where) const;
};

// Valid names of each axis, for run-time selection and error messages.
const std::vector<std::string>& normalTypeNames();
const std::vector<std::string>& dampingTypeNames();
const std::vector<std::string>& tangentialTypeNames();
const std::vector<std::string>& rollingTypeNames();

NormalType normalTypeFromName(const std::string& name);
DampingType dampingTypeFromName(const std::string& name);
TangentialType tangentialTypeFromName(const std::string& name);
RollingType rollingTypeFromName(const std::string& name);

const std::string& nameOf(NormalType);
const std::string& nameOf(DampingType);
const std::string& nameOf(TangentialType);
const std::string& nameOf(RollingType);

}
