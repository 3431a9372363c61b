#pragma once
// The clock inside a generation. A stopping criterion is asked between
// generations; on large problems one generation (or the first population, or
// the final post-processing) can take far longer than the time limit, so the
// construction, the local search and the post-processing count their work on
// a Deadline and stop when it expires. The clock is read once every kStride
// units of work (a unit is about one move's cost delta), so counting is a
// compare and an add.

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace missionplan {

/// Asked (on the calling thread, at most every Deadline::kPollSeconds) whether
/// the user asked the run to stop (Ctrl-C); true = stop now.
using InterruptCheck = std::function<bool()>;

class Deadline {
public:
    using Clock = std::chrono::steady_clock;
    /// Units of work between two reads of the clock.
    static constexpr std::uint64_t kStride = 1u << 13;
    /// Seconds between two calls of the interrupt check.
    static constexpr double kPollSeconds = 0.02;

    /// Never expires.
    Deadline() : start_(Clock::now()) {}

    /// Expires `seconds` after `start` (infinity: never), when `interrupted`
    /// says so, or when another deadline sharing `shared` (the islands of one
    /// run) expired.
    Deadline(Clock::time_point start, double seconds, InterruptCheck interrupted = {},
             std::atomic<bool>* shared = nullptr)
        : start_(start), interrupted_(std::move(interrupted)), shared_(shared) {
        timed_ = std::isfinite(seconds);
        if (timed_) end_ = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
        active_ = timed_ || interrupted_ || shared_;
    }

    /// Counts `work` units; true once the deadline expired.
    bool tick(std::uint64_t work = 1) {
        if (expired_) return true;
        if (!active_) return false;
        work_ += work;
        if (work_ < kStride) return false;
        work_ = 0;
        return check();
    }

    /// Reads the clock now; true once the deadline expired.
    bool check() {
        if (expired_) return true;
        if (!active_) return false;
        if (shared_ && shared_->load(std::memory_order_relaxed)) return expire(false);
        const Clock::time_point now = Clock::now();
        if (timed_ && now >= end_) return expire(false);
        if (interrupted_ && now - lastPoll_ >= std::chrono::duration<double>(kPollSeconds)) {
            lastPoll_ = now;
            if (interrupted_()) return expire(true);
        }
        return false;
    }

    /// Whether it expired (without reading the clock).
    bool expired() const noexcept { return expired_; }
    /// Whether it expired because the interrupt check said stop.
    bool interrupted() const noexcept { return byInterrupt_; }
    /// Whether it has a time limit.
    bool timed() const noexcept { return timed_; }
    /// Whether it can expire at all (a time limit, an interrupt check or islands).
    bool active() const noexcept { return active_; }
    /// Seconds since the start.
    double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    Clock::time_point start() const noexcept { return start_; }

private:
    bool expire(bool byInterrupt) {
        expired_ = true;
        byInterrupt_ = byInterrupt;
        if (shared_) shared_->store(true, std::memory_order_relaxed);
        return true;
    }

    Clock::time_point start_;
    Clock::time_point end_{};
    Clock::time_point lastPoll_{};
    InterruptCheck interrupted_;
    std::atomic<bool>* shared_ = nullptr;
    std::uint64_t work_ = kStride;  // the first tick reads the clock
    bool timed_ = false;
    bool active_ = false;
    bool expired_ = false;
    bool byInterrupt_ = false;
};

/// Counts work on `d` when there is one; true once it expired.
inline bool tick(Deadline* d, std::uint64_t work = 1) { return d != nullptr && d->tick(work); }

}  // namespace missionplan
