#pragma once
// Private to the exact solvers: the clock, the limits of ExactParams, the
// progress callback and the words of the "gave up after N states" message.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>

#include "solve/ExactSolver.h"
#include "solve/KeyTable.h"

namespace missionplan::detail {

class SearchLimits {
public:
    /// Why a search stopped early.
    enum class Stop { None, States, Memory, Time, Interrupted };

    SearchLimits(const ExactParams& params, const ProgressCallback& progress)
        : params_(params), progress_(progress), start_(std::chrono::steady_clock::now()) {}

    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

    /// The state limit, clamped to what 32-bit ids can hold.
    std::uint64_t maxStates() const noexcept { return std::min<std::uint64_t>(params_.maxStates, KeyTable::maxSize); }

    /// Called after each expansion that tried `moves` moves: the memory limit
    /// every 64 expansions, the clock every 256 expansions or 2^14 moves
    /// (an expansion on 1,000 sites tries 1,000: 256 of them overshot a 1 s
    /// limit by 0.7 s), the progress callback every 2^14 expansions
    /// (bestCost is the frontier cost, a lower bound on the optimum).
    Stop afterExpansion(std::uint64_t expanded, double frontier, std::size_t bytes, std::uint64_t moves = 0) {
        if ((expanded & 63) == 0 && params_.memoryLimitMb > 0 &&
            static_cast<double>(bytes) > params_.memoryLimitMb * 1048576.0)
            return Stop::Memory;
        moves_ += moves;
        const bool clock = (expanded & 255) == 0 || moves_ >= (1u << 14);
        if (clock) moves_ = 0;
        if (clock && elapsed() > params_.timeLimit) return Stop::Time;
        if (progress_ && (expanded & ((1u << 14) - 1)) == 0) {
            Progress p;
            p.generation = ++reports_;
            p.bestCost = frontier;
            p.evaluations = expanded;
            p.elapsed = elapsed();
            if (!progress_(p)) return Stop::Interrupted;
        }
        return Stop::None;
    }

    /// stopReason for an early stop after storing `states` states.
    std::string reason(Stop stop, std::uint64_t states) const {
        std::ostringstream s;
        if (stop == Stop::Interrupted) return "interrupted";
        s << "gave up after " << states << " states (limit: ";
        switch (stop) {
            case Stop::States:
                s << "max_states = " << params_.maxStates;
                break;
            case Stop::Memory:
                s << "memory_limit_mb = " << params_.memoryLimitMb << " MiB";
                break;
            case Stop::Time:
                s << "time_limit = " << params_.timeLimit << " s";
                break;
            default:
                break;
        }
        s << ")";
        return s.str();
    }

private:
    const ExactParams& params_;
    const ProgressCallback& progress_;
    std::chrono::steady_clock::time_point start_;
    int reports_ = 0;
    std::uint64_t moves_ = 0;
};

/// Every reachable live state was expanded without reaching the goal: the
/// search proved that no valid plan exists (`ucs`, `exact` and its seen-set form).
inline void markProvedInfeasible(Result& r, int tasksCompleted) {
    r.valid = false;
    r.optimal = false;
    r.provedInfeasible = true;
    r.tasksCompleted = tasksCompleted;
    r.stopReason = "proved infeasible: no valid plan exists";
}

}  // namespace missionplan::detail
