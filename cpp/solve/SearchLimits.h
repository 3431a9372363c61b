#pragma once
// Private to the exact solvers: the clock, the stopping criteria
// (ExactParams::stoppingCriterion), the progress callback and the words of
// the "gave up after N states" message.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>

#include "solve/ExactSolver.h"
#include "solve/KeyTable.h"
#include "solve/StoppingCriterion.h"

namespace missionplan::detail {

class SearchLimits {
public:
    /// Why a search stopped early: a criterion said stop (its state limit
    /// met while storing a state, or any criterion after an expansion), or
    /// the progress callback asked it to.
    enum class Stop { None, States, Limit, Interrupted };

    SearchLimits(StoppingCriterionPtr stop, const ProgressCallback& progress)
        : stop_(std::move(stop)), progress_(progress), start_(std::chrono::steady_clock::now()) {}

    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

    /// The state limit, clamped to what 32-bit ids can hold.
    std::uint64_t maxStates() const noexcept { return std::min<std::uint64_t>(stop_->stateLimit(), KeyTable::maxSize); }

    /// The criteria's time limit (infinity when none), for the work before the search.
    double timeLimit() const { return stop_->timeLimit(); }

    /// Called after each expansion that tried `moves` moves: the criteria
    /// see the memory every 64 expansions and the clock every 256
    /// expansions or 2^14 moves (an expansion on 1,000 sites tries 1,000:
    /// 256 of them overshot a 1 s limit by 0.7 s); the progress callback
    /// every 2^14 expansions (bestCost is the frontier cost, a lower bound
    /// on the optimum).
    Stop afterExpansion(std::uint64_t expanded, double frontier, std::size_t bytes, std::uint64_t moves = 0) {
        const bool memory = (expanded & 63) == 0;
        moves_ += moves;
        const bool clock = (expanded & 255) == 0 || moves_ >= (1u << 14);
        if (clock) moves_ = 0;
        if (memory || clock) {
            // A reading not taken now is one the criteria let pass before.
            status_.evaluations = expanded;
            if (memory) status_.bytes = bytes;
            if (clock) status_.elapsed = elapsed();
            if (stop_->shouldStop(status_)) return Stop::Limit;
        }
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

    /// Reads the clock now: Stop::Limit when the criteria say stop.
    Stop checkClock() {
        status_.elapsed = elapsed();
        return stop_->shouldStop(status_) ? Stop::Limit : Stop::None;
    }

    /// stopReason for an early stop after storing `states` states:
    /// "gave up after N states (limit: max_states = N)" and the like.
    std::string reason(Stop stop, std::uint64_t states) const {
        if (stop == Stop::Interrupted) return "interrupted";
        SearchStatus s = status_;
        // The state limit is met only as a state is stored (Stop::States; at
        // the clamp of maxStates() if that is lower, the criterion is still
        // the one to name); any other stop was the memory or the clock.
        s.states = stop == Stop::States ? std::max(states, stop_->stateLimit()) : 0;
        const StoppingCriterion* c = stop_.get();
        if (const auto* any = dynamic_cast<const AnyOf*>(c))
            if (const StoppingCriterion* f = any->firing(s)) c = f;
        std::ostringstream os;
        os << "gave up after " << states << " states (limit: " << c->setting() << ")";
        return os.str();
    }

private:
    StoppingCriterionPtr stop_;
    const ProgressCallback& progress_;
    std::chrono::steady_clock::time_point start_;
    SearchStatus status_;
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
