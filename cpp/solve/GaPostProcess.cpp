// Post-processing of the GA's final plan (declared in GaOperators.h): delete,
// swap and replace moves until none improves the plan.

#include <utility>

#include "solve/GaOperators.h"

namespace missionplan {

namespace {

/// The moves on one plan, with the plan's prefix costs for O(1) cost deltas.
class PlanImprover {
public:
    PlanImprover(Verifier& verifier, const std::vector<int>& alphabet, std::vector<int>& plan, double& cost,
                 Deadline* deadline)
        : verifier_(verifier),
          costs_(verifier.costs()),
          alphabet_(alphabet),
          plan_(plan),
          cost_(cost),
          deadline_(deadline) {
        rebuildPrefix();
    }

    std::size_t evaluations() const noexcept { return evaluations_; }

    /// Cheap moves first: only moves that lower the cost of the untrimmed plan
    /// are verified (a valid one is then certainly an improvement). When none
    /// is left, one exact pass verifies the remaining moves too, since a move
    /// can also pay off by finishing the mission earlier (trimming more).
    void run(bool exactPhase) {
        for (;;) {
            while (pass(false)) {}
            if (!exactPhase || !pass(true)) break;
        }
        if (!expired()) tidy();
    }

    /// Drops visits that cost nothing and do nothing (a site repeated at zero
    /// cost, a detour through a site on the way): a delete that keeps the plan
    /// valid at no greater cost is kept, so the plan shows no useless stops.
    void tidy() {
        for (std::size_t i = 0; i < plan_.size();) {
            if (tick(deadline_, plan_.size())) break;
            const int here = plan_[i];
            plan_.erase(plan_.begin() + static_cast<std::ptrdiff_t>(i));
            ++evaluations_;
            verifier_.verify(plan_.data(), plan_.size(), check_, 1, false);
            if (check_.valid && check_.cost <= cost_) {
                plan_.resize(check_.length);
                cost_ = check_.cost;
                continue;
            }
            plan_.insert(plan_.begin() + static_cast<std::ptrdiff_t>(i), here);
            ++i;
        }
        rebuildPrefix();
    }

private:
    double leg(int from, int to) const noexcept { return costs_.leg(from, to); }
    int at(std::size_t i) const noexcept { return plan_[i]; }

    void rebuildPrefix() {
        prefix_.resize(plan_.size() + 1);
        prefix_[0] = 0.0;
        for (std::size_t q = 0; q < plan_.size(); ++q)
            prefix_[q + 1] = prefix_[q] + leg(q == 0 ? -1 : plan_[q - 1], plan_[q]);
    }

    bool expired() const noexcept { return deadline_ && deadline_->expired(); }

    // Keeps the candidate now in plan_ when it is valid and cheaper (trimmed).
    bool accept() {
        tick(deadline_, plan_.size());
        ++evaluations_;
        verifier_.verify(plan_.data(), plan_.size(), check_, 1, false);
        if (!check_.valid || !(check_.cost < cost_)) return false;
        plan_.resize(check_.length);
        cost_ = check_.cost;
        rebuildPrefix();
        return true;
    }

    // Whether a move with untrimmed cost change `delta`, whose first changed
    // position gets site `first`, is worth verifying in this phase.
    //
    // A move whose first changed position is i leaves plan[0..i) as it was.
    // The plan is trimmed, so the mission is not done within that prefix and
    // the new cost includes the leg into position i: if prefix[i] +
    // leg(plan[i-1], first) >= cost, the move cannot improve (an exact bound).
    bool worthTrying(std::size_t i, int first, double delta, bool exact) const {
        if (!exact) return delta < 0.0;
        if (delta < 0.0) return false;  // verified by the cheap phase already
        return prefix_[i] + leg(i == 0 ? -1 : at(i - 1), first) < cost_;
    }

    // One scan over positions. Cheap phase: every improving move is taken and
    // the scan goes on; returns whether any was. Exact phase: returns at the
    // first improvement, so the cheap phase resumes.
    bool pass(bool exact) {
        bool improved = false;
        // The moves at one position cost O(plan length + alphabet) deltas.
        for (std::size_t i = 0; i < plan_.size() && !tick(deadline_, plan_.size() + alphabet_.size()); ++i) {
            while (i < plan_.size() && movesAt(i, exact)) {
                improved = true;
                if (exact) return true;
            }
        }
        return improved;
    }

    // Tries the moves whose first changed position is i; true when one was kept.
    bool movesAt(std::size_t i, bool exact) {
        if (expired()) return false;
        const std::size_t len = plan_.size();
        const int before = i == 0 ? -1 : at(i - 1);
        const int here = at(i);
        const bool hasNext = i + 1 < len;
        const double out = hasNext ? leg(here, at(i + 1)) : 0.0;

        // Delete position i (deleting the last one would leave the mission
        // unfinished).
        if (hasNext) {
            const double delta = leg(before, at(i + 1)) - leg(before, here) - out;
            if (worthTrying(i, at(i + 1), delta, exact) && !expired()) {
                plan_.erase(plan_.begin() + static_cast<std::ptrdiff_t>(i));
                if (accept()) return true;
                plan_.insert(plan_.begin() + static_cast<std::ptrdiff_t>(i), here);
            }
        }
        // Swap positions i and j > i.
        for (std::size_t j = i + 1; j < len; ++j) {
            const int there = at(j);
            if (there == here) continue;
            const double after = j + 1 < len ? leg(there, at(j + 1)) : 0.0;
            const double afterNew = j + 1 < len ? leg(here, at(j + 1)) : 0.0;
            double delta;
            if (j == i + 1)
                delta = leg(before, there) + leg(there, here) + afterNew - leg(before, here) - out - after;
            else
                delta = leg(before, there) + leg(there, at(i + 1)) + leg(at(j - 1), here) + afterNew -
                        leg(before, here) - out - leg(at(j - 1), there) - after;
            if (!worthTrying(i, there, delta, exact)) continue;
            if (expired()) return false;
            std::swap(plan_[i], plan_[j]);
            if (accept()) return true;
            std::swap(plan_[i], plan_[j]);
        }
        // Replace position i by another site.
        for (int s : alphabet_) {
            if (s == here) continue;
            const double delta = leg(before, s) - leg(before, here) + (hasNext ? leg(s, at(i + 1)) - out : 0.0);
            if (!worthTrying(i, s, delta, exact)) continue;
            if (expired()) return false;
            plan_[i] = s;
            if (accept()) return true;
            plan_[i] = here;
        }
        return false;
    }

    Verifier& verifier_;
    const CostMatrix& costs_;
    const std::vector<int>& alphabet_;
    std::vector<int>& plan_;
    double& cost_;
    Deadline* deadline_;
    std::vector<double> prefix_;  // prefix_[q]: cost of driving S, plan[0], ..., plan[q-1]
    Verification check_;
    std::size_t evaluations_ = 0;
};

}  // namespace

std::size_t postProcessPlan(Verifier& verifier, const std::vector<int>& alphabet, std::vector<int>& plan, double& cost,
                            Deadline* deadline, bool exactPhase) {
    PlanImprover improver(verifier, alphabet, plan, cost, deadline);
    improver.run(exactPhase);
    return improver.evaluations();
}

}  // namespace missionplan
