// An in-process Transport for the tests of the distributed DEM: one thread
// per rank, each with its own World, exchanging through shared mailboxes
// with a barrier between the writes and the reads. It moves numbers exactly
// as an MPI transport does; the DEM code on both sides of it is the one that
// poroDemFoam -parallel runs (src/parallel only replaces this file's class).
#pragma once

#include "dem/DomainCommunicator.hpp"

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace demTest
{
class ThreadHub
{
public:
    explicit ThreadHub(int ranks)
        : mail_(ranks, std::vector<std::vector<double>>(ranks)), values_(ranks), maxima_(ranks), ranks_(ranks)
    {}

    int ranks() const { return ranks_; }

    // Runs body(rank) on one thread per rank; rethrows the first failure
    // (the other ranks are released from the barrier, not left hanging).
    void run(const std::function<void(int)>& body)
    {
        std::vector<std::thread> threads;
        std::vector<std::exception_ptr> errors(ranks_);
        for (int r = 0; r < ranks_; ++r)
            threads.emplace_back([&, r] {
                try { body(r); }
                catch (...)
                {
                    errors[r] = std::current_exception();
                    std::lock_guard<std::mutex> lock(mutex_);
                    aborted_ = true;
                    wake_.notify_all();
                }
            });
        for (auto& t : threads) t.join();
        for (auto& e : errors)
            if (e) std::rethrow_exception(e);
    }

    void barrier()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        const long generation = generation_;
        if (++waiting_ == ranks_)
        {
            waiting_ = 0;
            ++generation_;
            wake_.notify_all();
            return;
        }
        wake_.wait(lock, [&] { return generation_ != generation || aborted_; });
        if (aborted_) throw std::runtime_error("another rank failed");
    }

    std::vector<std::vector<std::vector<double>>> mail_;  // [from][to]
    std::vector<std::vector<double>> values_;
    std::vector<double> maxima_;

private:
    int ranks_;
    std::mutex mutex_;
    std::condition_variable wake_;
    int waiting_ = 0;
    long generation_ = 0;
    bool aborted_ = false;
};

class ThreadTransport final : public dem::Transport
{
public:
    ThreadTransport(ThreadHub& hub, int rank) : hub_(hub), rank_(rank) {}

    int rank() const override { return rank_; }
    int ranks() const override { return hub_.ranks(); }

    void exchange(const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& recv) override
    {
        hub_.mail_[rank_] = send;
        hub_.barrier();
        recv.resize(hub_.ranks());
        for (int r = 0; r < hub_.ranks(); ++r) recv[r] = hub_.mail_[r][rank_];
        hub_.barrier();
    }

    void sum(std::vector<double>& values) override
    {
        hub_.values_[rank_] = values;
        hub_.barrier();
        // in rank order on every rank: the same bits everywhere
        for (std::size_t k = 0; k < values.size(); ++k)
        {
            double s = 0.0;
            for (int r = 0; r < hub_.ranks(); ++r) s += hub_.values_[r][k];
            values[k] = s;
        }
        hub_.barrier();
    }

    double max(double x) override
    {
        hub_.maxima_[rank_] = x;
        hub_.barrier();
        double m = hub_.maxima_[0];
        for (int r = 1; r < hub_.ranks(); ++r) m = std::max(m, hub_.maxima_[r]);
        hub_.barrier();
        return m;
    }

private:
    ThreadHub& hub_;
    int rank_;
};
}
