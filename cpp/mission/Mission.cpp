#include "mission/Mission.h"

#include "mission/TaskCircuit.h"

#include <algorithm>
#include <stdexcept>

namespace missionplan {

Mission::Mission(std::vector<Task> tasks, std::vector<int> avoid, std::vector<std::string> siteNames,
                 std::vector<std::string> warnings)
    : tasks_(std::move(tasks)),
      avoid_(std::move(avoid)),
      siteNames_(std::move(siteNames)),
      warnings_(std::move(warnings)) {
    if (tasks_.empty()) throw std::invalid_argument("mission: a mission needs at least one task");
    const std::size_t n = siteNames_.size();
    avoidMask_.assign(n, 0);
    for (int a : avoid_) {
        if (a < 0 || static_cast<std::size_t>(a) >= n) throw std::invalid_argument("avoid: site index out of range");
        avoidMask_[static_cast<std::size_t>(a)] = 1;
    }
    atomIndex_.assign(tasks_.size() * n, -1);
    std::vector<std::uint8_t> named(n, 0);
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
        const Task& task = tasks_[t];
        maxProgram_ = std::max(maxProgram_, task.program().size());
        for (int i = 0; i < task.numAtoms(); ++i) {
            int site = task.atoms()[static_cast<std::size_t>(i)];
            if (site < 0 || static_cast<std::size_t>(site) >= n)
                throw std::invalid_argument("mission: site index out of range");
            if (atomIndex_[t * n + static_cast<std::size_t>(site)] != -1)
                throw std::invalid_argument("mission: a task names the same atom twice");
            atomIndex_[t * n + static_cast<std::size_t>(site)] = i;
            named[static_cast<std::size_t>(site)] = 1;
        }
    }
    for (std::size_t s = 0; s < n; ++s)
        if (named[s] && !avoidMask_[s]) namedSites_.push_back(static_cast<int>(s));
}

std::vector<std::uint8_t> Mission::forcedFalse(int t) const {
    const Task& task = this->task(t);
    std::vector<std::uint8_t> f(static_cast<std::size_t>(task.numAtoms()), 0);
    for (int i = 0; i < task.numAtoms(); ++i)
        f[static_cast<std::size_t>(i)] = isAvoided(task.atoms()[static_cast<std::size_t>(i)]);
    return f;
}

int Mission::firstUnsatisfiableTask() const {
    for (int t = 0; t < numTasks(); ++t)
        if (!task(t).satisfiable(forcedFalse(t))) return t;
    return -1;
}

MissionRest Mission::restAfter(const std::vector<int>& visits) const {
    const int k = numTasks();
    for (int s : visits)
        if (s < 0 || s >= numSites()) throw std::invalid_argument("visits: site index out of range");
    // The completions as the Verifier finds them (the spec's rule): a task
    // true on the empty segment is done at once, the first visit to an
    // avoided site stops the reading.
    MissionRest rest;
    int task = 0;
    std::size_t start = 0;  // visits before it belong to completed tasks
    auto skipTrivial = [&] {
        while (task < k && this->task(task).trueOnEmpty()) ++task;
    };
    skipTrivial();
    std::size_t maxAtoms = 0, maxGates = 0;
    for (const Task& t : tasks_) {
        maxAtoms = std::max(maxAtoms, static_cast<std::size_t>(t.numAtoms()));
        maxGates = std::max(maxGates, t.gates().size());
    }
    TaskCircuit circuit;
    circuit.reserve(maxAtoms, maxGates);
    if (task < k) circuit.reset(this->task(task));
    for (std::size_t p = 0; p < visits.size() && task < k; ++p) {
        const int s = visits[p];
        if (isAvoided(s)) break;
        const int li = localAtom(task, s);
        if (li < 0 || circuit.seen(li) || !circuit.see(li)) continue;
        ++task;
        start = p + 1;
        skipTrivial();
        if (task < k) circuit.reset(this->task(task));
    }
    rest.current = task;
    if (task == k) {
        rest.done = true;
        return rest;
    }
    const Task& cur = this->task(task);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(cur.numAtoms()), 0);
    for (std::size_t p = start; p < visits.size(); ++p) {
        const int li = localAtom(task, visits[p]);
        if (li >= 0) seen[static_cast<std::size_t>(li)] = 1;
    }
    for (int i = 0; i < cur.numAtoms(); ++i)
        if (seen[static_cast<std::size_t>(i)]) rest.seen.push_back(cur.atoms()[static_cast<std::size_t>(i)]);
    std::sort(rest.seen.begin(), rest.seen.end());
    rest.residual = Formula::residual(cur, seen);
    for (int t = task + 1; t < k; ++t) rest.remaining.push_back(Formula::residual(this->task(t), {}));
    return rest;
}

}  // namespace missionplan
