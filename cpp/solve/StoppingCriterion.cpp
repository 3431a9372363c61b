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

std::string MaxRuntime::setting() const {
    std::ostringstream os;
    os << "time_limit = " << seconds_ << " s";
    return os.str();
}

MaxStates::MaxStates(std::uint64_t n) : n_(n) {
    if (n < 1) throw InputError("max_states", "must be at least 1, got 0");
}
std::string MaxStates::describe() const { return std::to_string(n_) + " states"; }
std::string MaxStates::setting() const { return "max_states = " + std::to_string(n_); }

MaxMemory::MaxMemory(double mb) : mb_(mb) {
    if (!(mb > 0) || !std::isfinite(mb)) throw InputError("memory_limit_mb", "must be a finite number of MiB > 0");
}
std::string MaxMemory::describe() const {
    std::ostringstream os;
    os << mb_ << " MiB of memory";
    return os.str();
}
std::string MaxMemory::setting() const {
    std::ostringstream os;
    os << "memory_limit_mb = " << mb_ << " MiB";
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

std::uint64_t AnyOf::stateLimit() const {
    std::uint64_t n = std::numeric_limits<std::uint64_t>::max();
    for (const auto& c : criteria_) n = std::min(n, c->stateLimit());
    return n;
}

const StoppingCriterion* AnyOf::firing(const SearchStatus& s) const {
    for (const auto& c : criteria_)
        if (c->shouldStop(s)) return c.get();
    return nullptr;
}

std::string AnyOf::reason(const SearchStatus& s) const {
    const StoppingCriterion* c = firing(s);
    return c ? c->describe() : describe();
}

}  // namespace missionplan
