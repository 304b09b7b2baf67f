// Per-stage rolling restraint (model and plastic limit). Our reading of
// Table 2 of the paper: tests with and without rolling restraint that share
// a ball number have the same
// e0 to three digits (1/9, 2/10, 5/11, 6/12, 7/13, 8/14), so they were
// consolidated alike and differ in shearing only. A stage may therefore set
// the rolling model (`rolling` in its loadingProperties dictionary) and the
// plastic limit of the rolling moment (`rollingLimit`); the other
// coefficients of the laws stay the case's (demProperties).
//
// Switching off keeps each contact's rolling spring unused; switching on
// again later continues the springs from what they held (they start from
// zero when rolling was never on).
#pragma once

#include "dem/World.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lab
{
class StageRolling
{
public:
    // Captures the case's laws (the particle law and every wall's).
    explicit StageRolling(dem::World& world);

    // Gives both laws `rolling` and `rollingLimit` (the case's own when
    // unset). Throws dem::Error for a negative limit, and
    // dem::Error, naming `stage`, when linearSpring is asked of a law
    // without rolling coefficients (kr = etaR = 0) or when the stiffer law
    // puts the world's time step above World::maxTimeStepFactor x its
    // critical step.
    void apply(const std::optional<dem::RollingType>& rolling, const std::optional<double>& rollingLimit,
               const std::string& stage);

private:
    dem::World& world_;
    dem::ContactModel particleLaw_;
    std::vector<dem::ContactModel> wallLaws_;
};
}
