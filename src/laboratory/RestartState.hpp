// The restart state of the laboratory's stages, couplings and wall
// controllers: numbers by name, written with 17 significant digits by the
// application (foamIO) into <time>/uniform/ and handed back on a restart.
#pragma once

#include "dem/Error.hpp"
#include "dem/Walls.hpp"

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace lab
{
using RestartState = std::map<std::string, double>;

// The value of `key`; dem::Error naming the key if it is missing.
inline double restartValue(const RestartState& s, const std::string& key)
{
    const auto it = s.find(key);
    if (it == s.end()) dem::fail("restart state: no entry '", key, "'");
    return it->second;
}

// A count of the state (a step count, a controller's size): a whole number
// >= 0, refused otherwise (a negative one would wrap when converted).
inline std::size_t restartCount(const RestartState& s, const std::string& key)
{
    const double v = restartValue(s, key);
    if (!(v >= 0.0 && v <= 9007199254740992.0 && v == std::floor(v)))
        dem::fail("restart state: entry '", key, "' = ", v, " must be a whole number >= 0");
    return static_cast<std::size_t>(v);
}

// A controller's state as `<name>.size`, `<name>.0`, `<name>.1`, ...
inline void saveController(RestartState& s, const std::string& name, const dem::WallController* c)
{
    const std::vector<double> v = c ? c->state() : std::vector<double>{};
    s[name + ".size"] = static_cast<double>(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) s[name + "." + std::to_string(k)] = v[k];
}

inline void restoreController(const RestartState& s, const std::string& name, dem::WallController& c)
{
    const std::size_t n = restartCount(s, name + ".size");
    if (n > s.size()) dem::fail("restart state: entry '", name, ".size' = ", n, " but the state has ", s.size(), " entries");
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = restartValue(s, name + "." + std::to_string(k));
    c.setState(v);
}
}
