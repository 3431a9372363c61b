#pragma once
// Exact solvers: `exact` (Dijkstra over product states) and `ucs` (the
// paper's uniform-cost search over partial plans, kept as the baseline).

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "problem/Problem.h"
#include "solve/Result.h"
#include "solve/StoppingCriterion.h"

namespace missionplan {

struct ExactParams {
    /// Give up after storing this many states ("gave up after N states").
    std::uint64_t maxStates = 20'000'000;
    /// Give up when the search's own data passes this many MiB (0 = no limit).
    double memoryLimitMb = 4096.0;
    /// Give up after this many seconds (wall clock).
    double timeLimit = std::numeric_limits<double>::infinity();
    /// Key states by the current task's residual formula (true, the default)
    /// or, as before, by the raw set of its atoms seen with moves to every
    /// site (false; kept to check the residual search against).
    bool residualKeys = true;
    /// Guide the residual-keyed search by an admissible lower bound on the
    /// cost still to pay (A*; LowerBound.h): true, the default. False gives
    /// the plain Dijkstra, kept to check the bound against and to measure it.
    /// The result's cost is optimal either way; plans of tied optima may
    /// differ between the two.
    bool heuristic = true;
    void validate() const;
    /// The limits above as the solvers' one termination concept
    /// (StoppingCriterion.h): MaxStates, then MaxMemory and MaxRuntime when set.
    StoppingCriterionPtr stoppingCriterion() const;
};

namespace detail {
class ResidualModel;
class DetourTable;
class LowerBound;
}  // namespace detail

/// The exact search's size on a problem, from counts alone (no clock), for
/// solve="auto".
struct ExactEstimate {
    bool complete = false;        ///< counted to the end within the move budget
    std::uint64_t residuals = 0;  ///< residuals enumerated (all of them when complete)
    std::uint64_t states = 0;     ///< bound on the product states (residual, position)
    std::uint64_t moves = 0;      ///< bound on the moves the search examines
};

/// A* (or, with heuristic = false, Dijkstra) over product states (last
/// position, task index, residual of the current task: see ResidualModel.h),
/// guided by an admissible lower bound (LowerBound.h). Its two key forms and
/// UniformCostSearch below run on one driver (BestFirstSearch.h). Optimal
/// for any non-negative matrix:
/// from each state it moves to every site that changes the residual, and to
/// the sites a detour through which can be cheaper (DetourTable.h), so a
/// non-metric matrix whose shortcuts run through unnamed sites is handled
/// too. With residualKeys = false: states keyed by the seen atoms, moves to
/// every non-avoided site.
class ExactSolver {
public:
    explicit ExactSolver(const Problem& problem, ExactParams params = {});
    ~ExactSolver();
    ExactSolver(ExactSolver&&) noexcept;
    ExactSolver& operator=(ExactSolver&&) noexcept;

    /// On success `optimal` is true. On a limit, `valid` is false and
    /// stopReason says "gave up after N states" (or the time / memory limit).
    Result solve(const ProgressCallback& progress = {}) const;
    /// The same, given a valid plan (another solver's `incumbent`): states
    /// that cannot lead to a plan cheaper than it are neither stored nor
    /// expanded, and when the search proves that nothing is cheaper, the
    /// incumbent's plan is returned with `optimal` true. An invalid incumbent
    /// is ignored; so is any with residualKeys = false.
    Result solve(const Result& incumbent, const ProgressCallback& progress = {}) const;

    /// Enumerates the residuals (the work is kept for solve()) and bounds
    /// the search's size, stopping (complete = false) once the moves counted
    /// pass `moveBudget`. The table of detours costs O(n^3) to build: it is
    /// built only when a bound without it fits the budget, and `expired`
    /// (when given) is asked while building it; if it says stop, the
    /// estimate is incomplete.
    ExactEstimate estimate(std::uint64_t moveBudget, const std::function<bool()>& expired = {}) const;

private:
    Result solveSeenSet(const ProgressCallback& progress) const;
    Result solveResidual(const ProgressCallback& progress, const Result* incumbent) const;
    void prepareModel() const;
    /// False when `expired` stopped the detour table.
    bool prepareDetours(const std::function<bool()>& expired) const;

    const Problem* problem_;
    ExactParams params_;
    // Built on first use and shared by estimate() and solve().
    mutable std::unique_ptr<detail::ResidualModel> model_;
    mutable std::unique_ptr<detail::DetourTable> detours_;
    mutable std::unique_ptr<detail::LowerBound> bound_;
    mutable std::vector<int> moves_;
};

/// The paper's uniform-cost search over partial plans (no duplicate
/// detection), which stops scaling near 12 sites. Same limits as ExactSolver.
class UniformCostSearch {
public:
    explicit UniformCostSearch(const Problem& problem, ExactParams params = {});
    Result solve(const ProgressCallback& progress = {}) const;

private:
    const Problem* problem_;
    ExactParams params_;
};

}  // namespace missionplan
