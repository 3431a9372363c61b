#include "mission/Verifier.h"

#include <algorithm>

namespace missionplan {

Verifier::Verifier(const Mission& mission, const CostMatrix& costs) : mission_(&mission), costs_(&costs) {
    std::size_t maxAtoms = 0, maxGates = 0;
    for (const Task& t : mission.tasks()) {
        maxAtoms = std::max(maxAtoms, static_cast<std::size_t>(t.numAtoms()));
        maxGates = std::max(maxGates, t.gates().size());
    }
    circuit_.reserve(maxAtoms, maxGates);
}

void Verifier::verify(const int* plan, std::size_t len, Verification& out, int repeats, bool recordCompletion) {
    const Mission& m = *mission_;
    const int k = m.numTasks();
    out.valid = false;
    out.visitedAvoided = false;
    if (recordCompletion)
        out.completion.assign(static_cast<std::size_t>(k), -1);
    else
        out.completion.clear();

    int task = 0;
    std::size_t lastLength = 0;
    double cost = 0.0, lastCost = 0.0;

    // Tasks true on the empty segment are done at once, at the same position.
    auto skipTrivial = [&](long pos) {
        while (task < k && m.task(task).trueOnEmpty()) {
            if (recordCompletion) out.completion[static_cast<std::size_t>(task)] = pos;
            ++task;
        }
    };
    skipTrivial(0);
    if (task < k) circuit_.reset(m.task(task));

    const std::size_t total = len * static_cast<std::size_t>(std::max(repeats, 0));
    int prev = -1;
    std::size_t idx = 0;
    for (std::size_t p = 0; p < total && task < k; ++p) {
        const int s = plan[idx];
        if (++idx == len) idx = 0;
        cost += costs_->leg(prev, s);
        prev = s;
        if (m.isAvoided(s)) {
            out.visitedAvoided = true;
            break;
        }
        const int li = m.localAtom(task, s);
        if (li < 0 || circuit_.seen(li)) continue;
        if (!circuit_.see(li)) continue;
        // Task done at position p+1; the next segment starts after it.
        if (recordCompletion) out.completion[static_cast<std::size_t>(task)] = static_cast<long>(p + 1);
        ++task;
        lastCost = cost;
        lastLength = p + 1;
        skipTrivial(static_cast<long>(p + 1));
        if (task < k) circuit_.reset(m.task(task));
    }
    out.tasksCompleted = task;
    out.valid = task == k;
    out.cost = lastCost;
    out.length = lastLength;
}

Verification verifyReference(const Mission& mission, const CostMatrix& costs, const std::vector<int>& plan) {
    const int k = mission.numTasks();
    const long L = static_cast<long>(plan.size());
    std::vector<long> v(static_cast<std::size_t>(k), -1);
    long prevV = 0;
    bool infinite = false;
    for (int i = 0; i < k && !infinite; ++i) {
        const Task& task = mission.task(i);
        std::vector<std::uint8_t> seen(static_cast<std::size_t>(task.numAtoms()), 0);
        if (task.evaluate(seen)) {
            v[static_cast<std::size_t>(i)] = prevV;
            continue;
        }
        long found = -1;
        for (long j = prevV + 1; j <= L && found < 0; ++j) {
            // Algorithm 2: the segment t(prevV+1 .. j), checked from scratch.
            std::fill(seen.begin(), seen.end(), 0);
            for (long q = prevV + 1; q <= j; ++q) {
                int li = mission.localAtom(i, plan[static_cast<std::size_t>(q - 1)]);
                if (li >= 0) seen[static_cast<std::size_t>(li)] = 1;
            }
            if (task.evaluate(seen)) found = j;
        }
        if (found < 0) {
            infinite = true;
        } else {
            v[static_cast<std::size_t>(i)] = found;
            prevV = found;
        }
    }
    // Global avoidance: the first visit to an avoided site cuts the mission.
    long firstAvoided = L + 1;
    for (long q = 1; q <= L; ++q)
        if (mission.isAvoided(plan[static_cast<std::size_t>(q - 1)])) {
            firstAvoided = q;
            break;
        }

    Verification out;
    out.completion.assign(static_cast<std::size_t>(k), -1);
    long lastPos = 0;
    int done = 0;
    for (int i = 0; i < k; ++i) {
        long vi = v[static_cast<std::size_t>(i)];
        if (vi < 0 || vi >= firstAvoided) break;
        out.completion[static_cast<std::size_t>(i)] = vi;
        lastPos = vi;
        ++done;
    }
    out.tasksCompleted = done;
    out.valid = done == k;
    out.visitedAvoided = !out.valid && firstAvoided <= L;
    out.length = static_cast<std::size_t>(lastPos);
    out.cost = costs.planCost(plan.data(), out.length);
    return out;
}

}  // namespace missionplan
