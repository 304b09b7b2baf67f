// The triaxial test: its stages (Stages.hpp) and the behaviour
// classification of a shearing history (Behaviour.hpp).
#pragma once

#include "laboratory/Behaviour.hpp"
#include "laboratory/Stages.hpp"
