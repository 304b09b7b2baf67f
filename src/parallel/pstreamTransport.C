#include "pstreamTransport.H"

#include "Pstream.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "scalarList.H"

namespace Foam
{
namespace poroDem
{

int pstreamTransport::rank() const
{
    return Pstream::myProcNo();
}


int pstreamTransport::ranks() const
{
    return Pstream::nProcs();
}


void pstreamTransport::exchange
(
    const std::vector<std::vector<double>>& send,
    std::vector<std::vector<double>>& recv
)
{
    const label n = Pstream::nProcs(), me = Pstream::myProcNo();
    recv.resize(std::size_t(n));
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label r = 0; r < n; ++r)
    {
        if (r == me) continue;
        const std::vector<double>& b = send[std::size_t(r)];
        UOPstream os(r, buffers);
        os << UList<scalar>(const_cast<scalar*>(b.data()), label(b.size()));
    }
    buffers.finishedSends();
    for (label r = 0; r < n; ++r)
    {
        if (r == me)
        {
            recv[std::size_t(r)] = send[std::size_t(r)];
            continue;
        }
        UIPstream is(r, buffers);
        scalarList b(is);
        recv[std::size_t(r)].assign(b.begin(), b.end());
    }
}


void pstreamTransport::sum(std::vector<double>& values)
{
    scalarList b(label(values.size()));
    forAll(b, k) b[k] = values[std::size_t(k)];
    Pstream::listCombineGather(b, plusEqOp<scalar>());
    Pstream::listCombineScatter(b);
    forAll(b, k) values[std::size_t(k)] = b[k];
}


double pstreamTransport::max(const double x)
{
    return returnReduce(x, maxOp<scalar>());
}

} // End namespace poroDem
} // End namespace Foam
