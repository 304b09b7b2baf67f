// Per-particle values held between coupling updates, keyed by particle id.
//
// A coupling that keeps per-particle state from one update to the next (the
// pressures and held forces of the measurement spheres, the cell hints of the
// particle-mesh map, the fluid forces of meshDarcy) stores it in the order of
// the particles at that time. The neighbour list reorders the particles, and
// particles may be added or removed: before the state is used again it has
// to follow its particles by id.
//
//   IdOrder      the ids in the order the values were stored; sync(ids)
//                brings it to the particles' current order and remembers,
//                for every current index, the index it had before (or none),
//                so that remap() carries any number of value vectors over
//                with one hash-map build per reorder.
//   HeldById<T>  one vector of values (`width` per particle) with its own
//                IdOrder: sync(ids) reorders the values, a particle that was
//                not there gets `fresh`.
//
// Header only; src/dem stays free of OpenFOAM.
#pragma once

#include "dem/Particles.hpp"

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dem
{
class IdOrder
{
public:
    static constexpr std::size_t none = std::size_t(-1);

    // false when ids equal the held ones (nothing to carry over); true when
    // the order or the set changed: ids become the held order and remap()
    // carries values stored in the previous order over to it.
    bool sync(const std::vector<ParticleId>& ids)
    {
        if (ids == ids_) return false;
        std::unordered_map<ParticleId, std::size_t> old;  // id -> index before
        old.reserve(ids_.size());
        for (std::size_t i = 0; i < ids_.size(); ++i) old.emplace(ids_[i], i);
        from_.assign(ids.size(), none);
        for (std::size_t i = 0; i < ids.size(); ++i)
        {
            const auto it = old.find(ids[i]);
            if (it != old.end()) from_[i] = it->second;
        }
        ids_ = ids;
        return true;
    }

    // After a sync() that returned true: values (width per particle, in the
    // order before it) in the current order; a particle without a block in
    // values (new, or values shorter than the old order) gets fresh.
    template<class T>
    void remap(std::vector<T>& values, const T& fresh, std::size_t width = 1) const
    {
        std::vector<T> before;
        before.swap(values);
        values.assign(from_.size()*width, fresh);
        for (std::size_t i = 0; i < from_.size(); ++i)
        {
            if (from_[i] != none && (from_[i] + 1)*width <= before.size())
                std::copy_n(before.begin() + from_[i]*width, width, values.begin() + i*width);
        }
    }

    // Values are stored anew in the order of ids (nothing to carry over)
    void reset(const std::vector<ParticleId>& ids)
    {
        ids_ = ids;
        from_.clear();
    }

    const std::vector<ParticleId>& ids() const { return ids_; }
    std::size_t size() const { return ids_.size(); }
    // Index before the last sync() of current index i (none: new particle)
    std::size_t from(std::size_t i) const { return from_[i]; }

private:
    std::vector<ParticleId> ids_;
    std::vector<std::size_t> from_;  // current index -> index before the last sync
};

template<class T>
class HeldById
{
public:
    explicit HeldById(T fresh = T{}, std::size_t width = 1) : fresh_(std::move(fresh)), width_(width) {}

    // Values per particle (changing it drops nothing: sync() re-sizes)
    std::size_t width() const { return width_; }
    void setWidth(std::size_t width)
    {
        if (width != width_) values_.clear();
        width_ = width;
    }

    // Follow the particles (ids in their current order): true when they
    // were reordered, added or removed (values carried over by id, fresh
    // for the new ones).
    bool sync(const std::vector<ParticleId>& ids)
    {
        if (!order_.sync(ids)) return false;
        order_.remap(values_, fresh_, width_);
        return true;
    }

    // Values (width() per particle) in the order of the last sync()
    std::vector<T>& values() { return values_; }
    const std::vector<T>& values() const { return values_; }
    T& operator[](std::size_t i) { return values_[i]; }
    const T& operator[](std::size_t i) const { return values_[i]; }
    T* block(std::size_t particle) { return values_.data() + particle*width_; }

    // Every value of the held particles set to fresh (size ids x width)
    void reset() { values_.assign(order_.size()*width_, fresh_); }

    const std::vector<ParticleId>& ids() const { return order_.ids(); }

private:
    IdOrder order_;
    std::vector<T> values_;
    T fresh_;
    std::size_t width_;
};
}
