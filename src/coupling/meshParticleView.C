#include "meshParticleView.H"
#include "demVectors.H"

#include "PstreamBuffers.H"
#include "boundBox.H"

#include <algorithm>
#include <numeric>

namespace Foam
{
namespace poroDem
{

namespace
{
// send[r] to rank r, recv[r] from rank r (recv[me] = send[me])
void exchange(const List<scalarList>& send, List<scalarList>& recv)
{
    const label me = Pstream::myProcNo();
    recv.setSize(Pstream::nProcs());
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(send, r)
    {
        if (r == me) continue;
        UOPstream os(r, buffers);
        os << send[r];
    }
    buffers.finishedSends();
    forAll(send, r)
    {
        if (r == me)
        {
            recv[r] = send[r];
            continue;
        }
        UIPstream is(r, buffers);
        is >> recv[r];
    }
}

scalar distanceTo(const boundBox& b, const point& x)
{
    scalar d2 = 0;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar e = max(max(b.min()[d] - x[d], x[d] - b.max()[d]), scalar(0));
        d2 += e*e;
    }
    return std::sqrt(d2);
}

// id, x, v, radius, density
constexpr label recordSize = 9;
}


meshParticleView::meshParticleView(const fvMesh& mesh)
:
    mesh_(mesh),
    sentIndex_(Pstream::nProcs()),
    receivedIndex_(Pstream::nProcs()),
    receivedIds_(Pstream::nProcs())
{}


void meshParticleView::build(const dem::Particles& owned, const scalar reach)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    List<boundBox> boxes(nProcs);
    boxes[me] = boundBox(mesh_.points(), false);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);

    ownedIds_.assign(owned.id.begin(), owned.id.begin() + owned.size());
    List<DynamicList<scalar>> out(nProcs);
    for (auto& s : sentIndex_) s.clear();
    for (std::size_t i = 0; i < owned.size(); ++i)
    {
        const point x = demIO::toVector(owned.x[i]);
        for (label r = 0; r < nProcs; ++r)
        {
            if (!(distanceTo(boxes[r], x) <= reach)) continue;
            const dem::Vec3& v = owned.v[i];
            for (const scalar a : {scalar(owned.id[i]), x.x(), x.y(), x.z(), v.x(), v.y(), v.z(),
                                   owned.radius[i], owned.density[i]})
            {
                out[r].append(a);
            }
            sentIndex_[r].push_back(i);
        }
    }
    List<scalarList> send(nProcs), recv;
    forAll(send, r) send[r].transfer(out[r]);
    exchange(send, recv);

    // The same balls from the same ranks in the same order as at the last
    // build (between migrations, most fluid steps): only their motion is new
    bool same = true;
    forAll(recv, r)
    {
        const std::vector<dem::ParticleId>& ids = receivedIds_[r];
        same = same && std::size_t(recv[r].size()) == ids.size()*recordSize;
        for (std::size_t j = 0; same && j < ids.size(); ++j)
        {
            const scalar* q = recv[r].cdata() + j*recordSize;
            const std::size_t i = receivedIndex_[r][j];
            same = dem::ParticleId(q[0]) == ids[j] && q[7] == particles_.radius[i] && q[8] == particles_.density[i];
        }
    }
    if (same)
    {
        forAll(recv, r)
        {
            for (std::size_t j = 0; j < receivedIds_[r].size(); ++j)
            {
                const scalar* q = recv[r].cdata() + j*recordSize;
                const std::size_t i = receivedIndex_[r][j];
                particles_.x[i] = dem::Vec3(q[1], q[2], q[3]);
                particles_.v[i] = dem::Vec3(q[4], q[5], q[6]);
            }
        }
        return;
    }

    // (rank, record) of every particle received, in rank order and each
    // owner's storage order: the DEM's spatial sort, so that neighbouring
    // balls map to neighbouring cells one after the other (sorted by id,
    // the kernel's gathers and the deposit's scatter jumped through memory)
    struct record { dem::ParticleId id; label rank; label k; };
    std::vector<record> all;
    forAll(recv, r)
    {
        for (label k = 0; k + recordSize <= recv[r].size(); k += recordSize)
        {
            all.push_back({dem::ParticleId(recv[r][k]), r, k});
        }
    }

    particles_ = dem::Particles();
    for (auto& s : receivedIndex_) s.clear();
    std::vector<std::vector<std::size_t>> byK(nProcs);
    for (label r = 0; r < nProcs; ++r) byK[r].resize(recv[r].size()/recordSize);
    halo_ = 0;
    for (const record& a : all)
    {
        const scalar* q = recv[a.rank].cdata() + a.k;
        const std::size_t i = particles_.addWithId
        (
            a.id, dem::Vec3(q[1], q[2], q[3]), q[7], q[8], dem::Vec3(q[4], q[5], q[6]), dem::Vec3::Zero()
        );
        byK[a.rank][a.k/recordSize] = i;
        if (a.rank != me) ++halo_;
    }
    for (label r = 0; r < nProcs; ++r)
    {
        receivedIndex_[r] = byK[r];
        receivedIds_[r].resize(byK[r].size());
        for (std::size_t j = 0; j < byK[r].size(); ++j) receivedIds_[r][j] = particles_.id[byK[r][j]];
    }
}


void meshParticleView::sumOverCopies(std::vector<double>& v, const std::size_t width) const
{
    const label nProcs = Pstream::nProcs();
    // The partial values to the owners
    List<scalarList> send(nProcs), recv;
    for (label r = 0; r < nProcs; ++r)
    {
        send[r].setSize(label(receivedIndex_[r].size()*width));
        label k = 0;
        for (const std::size_t i : receivedIndex_[r])
        {
            for (std::size_t c = 0; c < width; ++c) send[r][k++] = v[i*width + c];
        }
    }
    exchange(send, recv);
    // Summed by the owner in rank order
    std::vector<double> total(ownedIds_.size()*width, 0.0);
    for (label r = 0; r < nProcs; ++r)
    {
        label k = 0;
        for (const std::size_t j : sentIndex_[r])
        {
            for (std::size_t c = 0; c < width; ++c) total[j*width + c] += recv[r][k++];
        }
    }
    // ... and back to every copy
    for (label r = 0; r < nProcs; ++r)
    {
        send[r].setSize(label(sentIndex_[r].size()*width));
        label k = 0;
        for (const std::size_t j : sentIndex_[r])
        {
            for (std::size_t c = 0; c < width; ++c) send[r][k++] = total[j*width + c];
        }
    }
    exchange(send, recv);
    for (label r = 0; r < nProcs; ++r)
    {
        label k = 0;
        for (const std::size_t i : receivedIndex_[r])
        {
            for (std::size_t c = 0; c < width; ++c) v[i*width + c] = recv[r][k++];
        }
    }
}


void meshParticleView::toOwners
(
    const std::vector<double>& values,
    const std::vector<char>& found,
    const std::size_t width,
    std::vector<double>& owned
) const
{
    const label nProcs = Pstream::nProcs();
    List<scalarList> send(nProcs), recv;
    for (label r = 0; r < nProcs; ++r)
    {
        send[r].setSize(label(receivedIndex_[r].size()*(width + 1)));
        label k = 0;
        for (const std::size_t i : receivedIndex_[r])
        {
            send[r][k++] = found[i] ? 1 : 0;
            for (std::size_t c = 0; c < width; ++c) send[r][k++] = found[i] ? values[i*width + c] : 0;
        }
    }
    exchange(send, recv);
    owned.assign(ownedIds_.size()*width, 0.0);
    std::vector<char> taken(ownedIds_.size(), 0);
    // The first rank (in rank order) that found the centre: a centre on a
    // processor face is in the cells of both
    for (label r = 0; r < nProcs; ++r)
    {
        label k = 0;
        for (const std::size_t j : sentIndex_[r])
        {
            const bool f = recv[r][k++] > 0.5;
            if (f && !taken[j])
            {
                for (std::size_t c = 0; c < width; ++c) owned[j*width + c] = recv[r][k + label(c)];
                taken[j] = 1;
            }
            k += label(width);
        }
    }
    for (std::size_t j = 0; j < taken.size(); ++j)
    {
        if (!taken[j])
        {
            FatalErrorInFunction
                << "Particle id " << ownedIds_[j] << " (rank " << Pstream::myProcNo()
                << ") is outside the mesh: no processor's part of the mesh holds its centre"
                << exit(FatalError);
        }
    }
}

} // End namespace poroDem
} // End namespace Foam

// ************************************************************************* //
