#pragma once
// Stopping criteria as small composable objects (after PyVRP's MaxIterations,
// MaxRuntime, NoImprovement and OMPL's plannerOrTerminationCondition): the
// one termination concept of every solver. The GA asks them once per
// generation (and reads timeLimit() inside one); the exact searches (`exact`,
// its seen-set form, `ucs`) ask them after expansions (SearchLimits.h) and
// store no more than stateLimit() states.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace missionplan {

/// What a criterion may look at: updated by the GA once per generation, by
/// the exact searches every 64 expansions and whenever they read the clock.
struct SearchStatus {
    int generation = 0;                     ///< generations completed (GA)
    std::uint64_t evaluations = 0;          ///< plan evaluations (GA) or expansions (exact searches) so far
    double elapsed = 0.0;                   ///< seconds since the start
    int generationsWithoutImprovement = 0;  ///< GA
    std::uint64_t states = 0;               ///< states stored (exact searches)
    std::size_t bytes = 0;                  ///< the search's own data (exact searches)
};

class StoppingCriterion {
public:
    virtual ~StoppingCriterion() = default;
    /// True when the search should stop now.
    virtual bool shouldStop(const SearchStatus& s) const = 0;
    /// Human-readable reason, e.g. "100 generations".
    virtual std::string describe() const = 0;
    /// Whether the criterion depends on the clock (the plan then depends on the machine's speed).
    virtual bool usesClock() const { return false; }
    /// Seconds after which the criterion stops the run whatever else happens
    /// (infinity when none): the solver also reads the clock inside a
    /// generation (construction, local search, post-processing) against it.
    virtual double timeLimit() const { return std::numeric_limits<double>::infinity(); }
    /// The most states an exact search may store (no limit by default): the
    /// searches test it as they store each one.
    virtual std::uint64_t stateLimit() const { return std::numeric_limits<std::uint64_t>::max(); }
    /// The option that set it, as `keyword = value`, for the exact searches'
    /// "gave up after N states (limit: ...)"; describe() by default.
    virtual std::string setting() const { return describe(); }
};

using StoppingCriterionPtr = std::shared_ptr<const StoppingCriterion>;

class MaxGenerations final : public StoppingCriterion {
public:
    explicit MaxGenerations(int n);  ///< n >= 0
    bool shouldStop(const SearchStatus& s) const override { return s.generation >= n_; }
    std::string describe() const override;
    int limit() const noexcept { return n_; }

private:
    int n_;
};

class MaxEvaluations final : public StoppingCriterion {
public:
    explicit MaxEvaluations(std::uint64_t n);
    bool shouldStop(const SearchStatus& s) const override { return s.evaluations >= n_; }
    std::string describe() const override;

private:
    std::uint64_t n_;
};

class MaxRuntime final : public StoppingCriterion {
public:
    explicit MaxRuntime(double seconds);  ///< seconds >= 0, finite
    bool shouldStop(const SearchStatus& s) const override { return s.elapsed >= seconds_; }
    std::string describe() const override;
    std::string setting() const override;  ///< "time_limit = 10 s"
    bool usesClock() const override { return true; }
    double timeLimit() const override { return seconds_; }
    double seconds() const noexcept { return seconds_; }

private:
    double seconds_;
};

class NoImprovement final : public StoppingCriterion {
public:
    explicit NoImprovement(int generations);  ///< >= 1
    bool shouldStop(const SearchStatus& s) const override { return s.generationsWithoutImprovement >= n_; }
    std::string describe() const override;

private:
    int n_;
};

/// An exact search's state limit (`max_states`).
class MaxStates final : public StoppingCriterion {
public:
    explicit MaxStates(std::uint64_t n);  ///< n >= 1
    bool shouldStop(const SearchStatus& s) const override { return s.states >= n_; }
    std::string describe() const override;
    std::string setting() const override;
    std::uint64_t stateLimit() const override { return n_; }

private:
    std::uint64_t n_;
};

/// An exact search's memory limit (`memory_limit_mb`): its own data, in MiB.
class MaxMemory final : public StoppingCriterion {
public:
    explicit MaxMemory(double mb);  ///< mb > 0, finite
    bool shouldStop(const SearchStatus& s) const override { return static_cast<double>(s.bytes) > mb_ * 1048576.0; }
    std::string describe() const override;
    std::string setting() const override;

private:
    double mb_;
};

/// Stops as soon as any of its criteria does.
class AnyOf final : public StoppingCriterion {
public:
    explicit AnyOf(std::vector<StoppingCriterionPtr> criteria);  ///< non-empty
    bool shouldStop(const SearchStatus& s) const override;
    std::string describe() const override;
    bool usesClock() const override;
    double timeLimit() const override;          ///< the smallest of its criteria's
    std::uint64_t stateLimit() const override;  ///< the smallest of its criteria's
    /// The description of the first criterion that says stop.
    std::string reason(const SearchStatus& s) const;
    /// The first criterion that says stop (nullptr when none does).
    const StoppingCriterion* firing(const SearchStatus& s) const;

private:
    std::vector<StoppingCriterionPtr> criteria_;
};

}  // namespace missionplan
