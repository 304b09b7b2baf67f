// The restart state of the laboratory's stages, couplings and wall
// controllers: numbers by name, written with 17 significant digits by the
// application (foamIO) into <time>/uniform/ and handed back on a restart.
#pragma once

#include "dem/Error.hpp"
#include "dem/Walls.hpp"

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

// A controller's state as `<name>.size`, `<name>.0`, `<name>.1`, ...
inline void saveController(RestartState& s, const std::string& name, const dem::WallController* c)
{
    const std::vector<double> v = c ? c->state() : std::vector<double>{};
    s[name + ".size"] = static_cast<double>(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) s[name + "." + std::to_string(k)] = v[k];
}

inline void restoreController(const RestartState& s, const std::string& name, dem::WallController& c)
{
    const std::size_t n = static_cast<std::size_t>(restartValue(s, name + ".size"));
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = restartValue(s, name + "." + std::to_string(k));
    c.setState(v);
}
}
