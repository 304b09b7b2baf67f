#include "demDecomposition.H"
#include "demDictionaries.H"

#include "IOdictionary.H"
#include "Pstream.H"

namespace Foam
{
namespace poroDem
{

dem::BoxDecomposition readDemDecomposition(const Time& runTime, const dem::World& world)
{
    const IOdictionary dict
    (
        IOobject("decomposeParDict", runTime.system(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE, false)
    );
    const label nDomains = demIO::readCount(dict, "numberOfSubdomains", 1);
    if (nDomains != Pstream::nProcs())
    {
        FatalIOErrorInFunction(dict)
            << "numberOfSubdomains " << nDomains << " in " << dict.name() << " but the run has "
            << Pstream::nProcs() << " ranks (mpirun -np " << Pstream::nProcs() << ")" << nl
            << "    Decompose the case for the number of ranks it runs on (decomposePar -force), or run"
            << " it with mpirun -np " << nDomains << exit(FatalIOError);
    }
    const word method = demIO::readModelName(dict, "method", {"simple"});
    const dictionary& coeffs = dict.subDict(method + "Coeffs");
    const Vector<label> n = coeffs.get<Vector<label>>("n");
    if (n.x() < 1 || n.y() < 1 || n.z() < 1 || n.x()*n.y()*n.z() != nDomains)
    {
        FatalIOErrorInFunction(coeffs)
            << "n " << n << " in " << coeffs.name() << ": each must be >= 1 and their product "
            << n.x()*n.y()*n.z() << " must be numberOfSubdomains " << nDomains << exit(FatalIOError);
    }

    // The box of the whole set (the same on every rank: the same input)
    const dem::Particles& p = world.particles;
    dem::Vec3 lo = dem::Vec3::Zero(), hi = dem::Vec3::Zero();
    if (!p.empty())
    {
        lo = hi = p.x[0];
        for (std::size_t i = 0; i < p.size(); ++i) { lo = lo.cwiseMin(p.x[i]); hi = hi.cwiseMax(p.x[i]); }
    }
    try
    {
        return dem::BoxDecomposition(lo, hi, {int(n.x()), int(n.y()), int(n.z())});
    }
    catch (const dem::Error& e)
    {
        FatalIOErrorInFunction(coeffs) << coeffs.name() << ": " << e.what() << exit(FatalIOError);
    }
    return dem::BoxDecomposition(lo, hi, {1, 1, 1});  // not reached
}

} // End namespace poroDem
} // End namespace Foam
