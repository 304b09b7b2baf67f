// What a contact remembers between steps: the stored tangential spring force
// and the stored rolling moment, both acting on the contact's first body.
// Zero when the bodies are apart.
#pragma once

#include "dem/Vec3.hpp"

namespace dem
{
struct ContactHistory
{
    Vec3 shear = Vec3::Zero();
    Vec3 rolling = Vec3::Zero();

    bool isZero() const { return shear.isZero(0.0) && rolling.isZero(0.0); }
};
}
