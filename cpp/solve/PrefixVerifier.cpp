#include "solve/PrefixVerifier.h"

#include <algorithm>

namespace missionplan {

PrefixVerifier::PrefixVerifier(const Mission& mission, const CostMatrix& costs) : mission_(&mission), costs_(&costs) {
    std::size_t maxAtoms = 0, maxGates = 0;
    for (const Task& t : mission.tasks()) {
        maxAtoms = std::max(maxAtoms, static_cast<std::size_t>(t.numAtoms()));
        maxGates = std::max(maxGates, t.gates().size());
    }
    circuit_.reserve(maxAtoms, maxGates);
}

int PrefixVerifier::skipTrivial(int t) const noexcept {
    const Mission& m = *mission_;
    while (t < m.numTasks() && m.task(t).trueOnEmpty()) ++t;
    return t;
}

double PrefixVerifier::reset(const std::vector<int>& plan) {
    const Mission& m = *mission_;
    const int k = m.numTasks();
    ref_ = plan;
    completion_.assign(static_cast<std::size_t>(k), -1);
    segStart_.assign(static_cast<std::size_t>(k), 0);
    owner_.assign(plan.size(), k - 1);
    prefix_.assign(plan.size() + 1, 0.0);
    for (std::size_t q = 0; q < plan.size(); ++q)
        prefix_[q + 1] = prefix_[q] + costs_->leg(q == 0 ? -1 : plan[q - 1], plan[q]);
    int t = 0;
    for (int u = 0; u < skipTrivial(0); ++u) completion_[static_cast<std::size_t>(u)] = 0;
    t = skipTrivial(0);
    if (t < k) circuit_.reset(m.task(t));
    for (std::size_t p = 0; p < plan.size() && t < k; ++p) {
        owner_[p] = t;
        const int li = m.localAtom(t, plan[p]);
        if (li < 0 || circuit_.seen(li) || !circuit_.see(li)) continue;
        completion_[static_cast<std::size_t>(t)] = static_cast<long>(p + 1);
        const int next = skipTrivial(t + 1);
        for (int u = t + 1; u < next; ++u) completion_[static_cast<std::size_t>(u)] = static_cast<long>(p + 1);
        for (int u = t + 1; u <= next && u < k; ++u) segStart_[static_cast<std::size_t>(u)] = p + 1;
        t = next;
        if (t < k) circuit_.reset(m.task(t));
    }
    return prefix_.back();
}

bool PrefixVerifier::verify(const int* cand, std::size_t len, std::size_t first, long last, double& cost,
                            std::size_t& length) {
    const Mission& m = *mission_;
    const int k = m.numTasks();
    const long shift = static_cast<long>(len) - static_cast<long>(ref_.size());
    // Restart at the start of the segment holding `first` (tasks done before
    // it are done in the candidate too: its prefix is the reference's).
    int t = skipTrivial(0);
    if (!owner_.empty()) t = owner_[std::min(first, owner_.size() - 1)];
    if (t >= k) {
        length = 0;
        cost = 0.0;
        return true;
    }
    std::size_t p = segStart_[static_cast<std::size_t>(t)];
    double c = prefix_[p];
    circuit_.reset(m.task(t));
    for (; p < len; ++p) {
        const int s = cand[p];
        c += costs_->leg(p == 0 ? -1 : cand[p - 1], s);
        if (m.isAvoided(s)) return false;
        const int li = m.localAtom(t, s);
        if (li < 0 || circuit_.seen(li) || !circuit_.see(li)) continue;
        // Task t done after p + 1 positions.
        const long done = static_cast<long>(p) + 1;
        const int finished = t;
        t = skipTrivial(t + 1);
        if (t >= k) {
            cost = c;
            length = p + 1;
            return true;
        }
        if (static_cast<long>(p) > last && completion_[static_cast<std::size_t>(finished)] == done - shift) {
            // Beyond the change and in step with the reference: the rest of
            // the candidate is the reference's rest, read from the same state.
            const std::size_t refPos = static_cast<std::size_t>(done - shift);
            cost = c + (prefix_.back() - prefix_[refPos]);
            length = ref_.size() + static_cast<std::size_t>(shift);
            return true;
        }
        circuit_.reset(m.task(t));
    }
    return false;
}

double PrefixVerifier::permutedCost(const int* cand, std::size_t first, std::size_t last) const {
    // The legs into positions first .. last + 1 change; the rest are the
    // reference's.
    const std::size_t len = ref_.size(), end = std::min(last + 1, len - 1);
    double c = prefix_[first];
    for (std::size_t p = first; p <= end; ++p) c += costs_->leg(p == 0 ? -1 : cand[p - 1], cand[p]);
    return c + (prefix_.back() - prefix_[end + 1]);
}

void PrefixVerifier::adoptPermutation(const int* cand, std::size_t first, std::size_t last) {
    const std::size_t len = ref_.size(), end = std::min(last + 1, len - 1);
    for (std::size_t p = first; p <= last; ++p) ref_[p] = cand[p];
    const double before = prefix_[end + 1];
    for (std::size_t p = first; p <= end; ++p)
        prefix_[p + 1] = prefix_[p] + costs_->leg(p == 0 ? -1 : ref_[p - 1], ref_[p]);
    const double shift = prefix_[end + 1] - before;
    for (std::size_t q = end + 2; q <= len; ++q) prefix_[q] += shift;
}

}  // namespace missionplan
