#include "solve/StoppingCriterion.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/Error.h"

namespace missionplan {

MaxGenerations::MaxGenerations(int n) : n_(n) {
    if (n < 0) throw InputError("max_generations", "must be >= 0");
}
std::string MaxGenerations::describe() const { return std::to_string(n_) + " generations"; }

MaxEvaluations::MaxEvaluations(std::uint64_t n) : n_(n) {}
std::string MaxEvaluations::describe() const { return std::to_string(n_) + " evaluations"; }

MaxRuntime::MaxRuntime(double seconds) : seconds_(seconds) {
    if (!(seconds >= 0) || !std::isfinite(seconds))
        throw InputError("max_runtime", "must be a finite number of seconds >= 0");
}
std::string MaxRuntime::describe() const {
    std::ostringstream os;
    os << "time limit of " << seconds_ << " s";
    return os.str();
}

NoImprovement::NoImprovement(int generations) : n_(generations) {
    if (generations < 1) throw InputError("no_improvement", "must be >= 1");
}
std::string NoImprovement::describe() const { return "no improvement for " + std::to_string(n_) + " generations"; }

AnyOf::AnyOf(std::vector<StoppingCriterionPtr> criteria) : criteria_(std::move(criteria)) {
    if (criteria_.empty()) throw InputError("stop", "at least one stopping criterion is needed");
    for (const auto& c : criteria_)
        if (!c) throw InputError("stop", "null stopping criterion");
}

bool AnyOf::shouldStop(const SearchStatus& s) const {
    for (const auto& c : criteria_)
        if (c->shouldStop(s)) return true;
    return false;
}

std::string AnyOf::describe() const {
    std::string d;
    for (const auto& c : criteria_) d += (d.empty() ? "" : " or ") + c->describe();
    return d;
}

bool AnyOf::usesClock() const {
    for (const auto& c : criteria_)
        if (c->usesClock()) return true;
    return false;
}

double AnyOf::timeLimit() const {
    double t = std::numeric_limits<double>::infinity();
    for (const auto& c : criteria_) t = std::min(t, c->timeLimit());
    return t;
}

std::string AnyOf::reason(const SearchStatus& s) const {
    for (const auto& c : criteria_)
        if (c->shouldStop(s)) return c->describe();
    return describe();
}

}  // namespace missionplan
