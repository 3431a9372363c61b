#pragma once
// Stopping criteria as small composable objects (after PyVRP's MaxIterations,
// MaxRuntime, NoImprovement and OMPL's plannerOrTerminationCondition).

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace missionplan {

/// What a criterion may look at, updated by the solver once per generation.
struct SearchStatus {
    int generation = 0;             ///< generations completed
    std::uint64_t evaluations = 0;  ///< plan evaluations so far
    double elapsed = 0.0;           ///< seconds since the start
    int generationsWithoutImprovement = 0;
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

/// Stops as soon as any of its criteria does.
class AnyOf final : public StoppingCriterion {
public:
    explicit AnyOf(std::vector<StoppingCriterionPtr> criteria);  ///< non-empty
    bool shouldStop(const SearchStatus& s) const override;
    std::string describe() const override;
    bool usesClock() const override;
    double timeLimit() const override;  ///< the smallest of its criteria's
    /// The description of the first criterion that says stop.
    std::string reason(const SearchStatus& s) const;

private:
    std::vector<StoppingCriterionPtr> criteria_;
};

}  // namespace missionplan
