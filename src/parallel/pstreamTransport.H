/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::pstreamTransport

Description
    dem::Transport over OpenFOAM's Pstream (MPI): the DEM's exchanges
    between ranks (dem/DomainCommunicator.hpp) as point-to-point buffers,
    its sums as a gather to the master and a scatter of the result, so that
    every rank has the same bits (the walls, moved on every rank, stay
    identical).

SourceFiles
    pstreamTransport.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_pstreamTransport_H
#define poroDem_pstreamTransport_H

#include "dem/DomainCommunicator.hpp"

namespace Foam
{
namespace poroDem
{

class pstreamTransport final : public dem::Transport
{
public:
    int rank() const override;
    int ranks() const override;
    void exchange(const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& recv) override;
    void sum(std::vector<double>& values) override;
    double max(double x) override;
};

} // End namespace poroDem
} // End namespace Foam

#endif
