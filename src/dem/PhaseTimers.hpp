// Wall-clock totals of the parts of a step, for the coupled-step benchmark
// and the studies (benchmarks/coupledStep). Off by default: a disabled
// Scope costs one branch and no clock read; enabled, two steady_clock reads
// per scope (~50 ns). Names are given once (add) and timed by index.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace dem
{
class PhaseTimers
{
public:
    explicit PhaseTimers(bool enabled = false) : enabled_(enabled) {}

    void enable(bool on) { enabled_ = on; }
    bool enabled() const { return enabled_; }

    // A new phase; returns its index for time()
    std::size_t add(const std::string& name)
    {
        names_.push_back(name);
        seconds_.push_back(0.0);
        counts_.push_back(0);
        return names_.size() - 1;
    }

    // Adds the time from its construction to its destruction to phase k
    class Scope
    {
    public:
        Scope(PhaseTimers& t, std::size_t k) : t_(t.enabled_ ? &t : nullptr), k_(k)
        {
            if (t_) start_ = std::chrono::steady_clock::now();
        }
        ~Scope()
        {
            if (!t_) return;
            t_->seconds_[k_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
            ++t_->counts_[k_];
        }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        PhaseTimers* t_;
        std::size_t k_;
        std::chrono::steady_clock::time_point start_;
    };
    Scope time(std::size_t k) { return Scope(*this, k); }

    std::size_t size() const { return names_.size(); }
    const std::string& name(std::size_t k) const { return names_[k]; }
    double seconds(std::size_t k) const { return seconds_[k]; }
    std::size_t count(std::size_t k) const { return counts_[k]; }

private:
    bool enabled_;
    std::vector<std::string> names_;
    std::vector<double> seconds_;
    std::vector<std::size_t> counts_;
};
}
