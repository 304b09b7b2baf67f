// The DEM core reports bad input and broken invariants by throwing dem::Error.
// Applications catch it and turn it into an OpenFOAM FatalError (or a message
// and a non-zero exit); the library itself never aborts.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace dem
{
class Error : public std::runtime_error
{
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Build a message from stream-able parts: fail("particle ", id, " has r = ", r)
template<class... Parts>
[[noreturn]] void fail(const Parts&... parts)
{
    std::ostringstream os;
    (os << ... << parts);
    throw Error(os.str());
}
}
