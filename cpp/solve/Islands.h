#pragma once
// The default preset's parallel mode: independent GaPlanSearch islands, one
// per thread, each with its own Rng seeded from the master seed, run in
// lockstep one generation at a time; every `migrationInterval` generations
// each island receives the best plan of its neighbour on a ring. Everything
// that depends on more than one island happens between generations, on the
// calling thread, so the same seed and thread count give the same plan.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "solve/Deadline.h"
#include "solve/GaPlanSearch.h"

namespace missionplan {

class Islands {
public:
    Islands(const Problem& problem, const GaParams& params, std::uint64_t seed);
    ~Islands();
    Islands(const Islands&) = delete;
    Islands& operator=(const Islands&) = delete;

    /// Gives every island a deadline `seconds` after `start` (infinity:
    /// none); island 0, on the calling thread, also polls `interrupted`. When
    /// one island's deadline expires, all of them stop.
    void setDeadline(Deadline::Clock::time_point start, double seconds, InterruptCheck interrupted);
    /// Whether the run's deadline expired (time, interrupt), and by interrupt.
    bool expired() const noexcept { return shared_.load(std::memory_order_relaxed); }
    bool interrupted() const noexcept { return !deadlines_.empty() && deadlines_[0].interrupted(); }
    /// The earliest time an island held a valid plan; negative when none did.
    double firstValidS() const;

    void initialise();
    /// One generation of every island (in parallel), then migration when due.
    /// Returns whether the overall best improved.
    bool generation();

    const PlanIndividual& best() const noexcept { return best_; }
    int validCount() const;
    std::uint64_t evaluations() const;

    /// Seed of island i: the master seed for island 0, a splitmix64 mix of
    /// the seed and i for the others.
    static std::uint64_t islandSeed(std::uint64_t seed, std::size_t i) noexcept;

private:
    enum class Job { None, Initialise, Generation, Quit };
    void runAll(Job job);
    void worker(std::size_t i);
    void doJob(std::size_t i, Job job);
    void updateBest();

    std::vector<std::unique_ptr<GaPlanSearch>> islands_;
    std::vector<Deadline> deadlines_;  // one per island, sized once (islands hold pointers)
    std::atomic<bool> shared_{false};
    std::vector<std::uint8_t> improved_;
    int migrationInterval_;
    int generations_ = 0;
    PlanIndividual best_;

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    Job job_ = Job::None;
    std::uint64_t round_ = 0;
    std::size_t pending_ = 0;
};

}  // namespace missionplan
