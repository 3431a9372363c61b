#include "solve/ResidualModel.h"

#include <algorithm>

namespace missionplan::detail {

namespace {

bool bitOf(const std::uint64_t* set, int i) noexcept { return (set[i >> 6] >> (i & 63)) & 1; }

}  // namespace

ResidualModel::ResidualModel(const Mission& mission) : mission_(&mission) {
    const int k = mission.numTasks();
    tasks_.resize(static_cast<std::size_t>(k));
    std::size_t maxGates = 1, maxWords = 1;
    for (int t = 0; t < k; ++t) {
        TaskModel& tm = tasks_[static_cast<std::size_t>(t)];
        const Task& task = mission.task(t);
        tm.task = &task;
        tm.numAtoms = task.numAtoms();
        tm.numGates = static_cast<int>(task.gates().size());
        tm.root = task.rootGate();
        tm.rootAtom = task.rootAtom();
        tm.monotone = std::none_of(task.gates().begin(), task.gates().end(), [](const Gate& g) { return g.negate; });
        tm.forced = mission.forcedFalse(t);
        tm.setWords = std::max<std::size_t>(1, (static_cast<std::size_t>(tm.numAtoms) + 63) / 64);
        tm.keyWords = std::max<std::size_t>(1, (2 * static_cast<std::size_t>(tm.numGates) + tm.numAtoms + 63) / 64);
        tm.keys = KeyTable(tm.keyWords);
        // Inputs per gate, in CSR form: atom inputs (with multiplicity, as
        // the circuit counts them) and gate inputs.
        const auto G = static_cast<std::size_t>(tm.numGates);
        std::vector<std::vector<int>> atomsOf(G), gatesOf(G);
        for (int a = 0; a < tm.numAtoms; ++a)
            for (const int* g = task.atomGatesBegin(a); g != task.atomGatesEnd(a); ++g)
                atomsOf[static_cast<std::size_t>(*g)].push_back(a);
        for (std::size_t g = 0; g < G; ++g)
            if (task.gates()[g].parent >= 0)
                gatesOf[static_cast<std::size_t>(task.gates()[g].parent)].push_back(static_cast<int>(g));
        tm.inputStart.push_back(0);
        tm.gateInputStart.push_back(0);
        for (std::size_t g = 0; g < G; ++g) {
            tm.atomInputs.insert(tm.atomInputs.end(), atomsOf[g].begin(), atomsOf[g].end());
            tm.gateInputs.insert(tm.gateInputs.end(), gatesOf[g].begin(), gatesOf[g].end());
            tm.inputStart.push_back(static_cast<int>(tm.atomInputs.size()));
            tm.gateInputStart.push_back(static_cast<int>(tm.gateInputs.size()));
        }
        // residualBound(): undecided states per gate, inputs first, and
        // whether each gate can end up decided true / false at all.
        std::vector<double> undecided(G, 0.0);
        std::vector<char> canTrue(G, 0), canFalse(G, 0);
        for (std::size_t g = 0; g < G; ++g) {
            const Gate& gate = task.gates()[g];
            const int th = gate.threshold;
            int inputs = 0, trueInputs = 0, falseInputs = 0;
            std::vector<double> dp(static_cast<std::size_t>(std::max(th, 1)), 0.0);  // dp[j]: j inputs true
            dp[0] = 1.0;
            // The update is O(threshold) per input, so a gate of n inputs
            // would cost O(n^2): skip the inputs that leave dp as it is (a
            // never-true input with one state), shift once for the always-true
            // ones, and stop counting when the bound is infinite anyway.
            int alwaysTrue = 0;
            bool saturated = false;
            // One input: `a` states that are not true; `t`: whether it can be true.
            auto input = [&](double a, bool t, bool f) {
                ++inputs;
                trueInputs += t;
                falseInputs += f;
                if (a == 0.0 && t) {
                    ++alwaysTrue;
                    return;
                }
                if (saturated || (a == 1.0 && !t)) return;
                double total = 0.0;
                for (std::size_t j = dp.size() - 1; j >= 1; --j) {
                    dp[j] = std::min(1e300, dp[j] * a + (t ? dp[j - 1] : 0.0));
                    total += dp[j];
                }
                dp[0] = std::min(1e300, dp[0] * a);
                saturated = total + dp[0] >= 1e300;
            };
            for (int a : atomsOf[g]) {
                const bool forced = tm.forced[static_cast<std::size_t>(a)] != 0;
                input(1.0, !forced, forced);  // unseen (or avoided, then false)
            }
            for (int c : gatesOf[g]) {
                const auto ci = static_cast<std::size_t>(c);
                input(undecided[ci] + (canFalse[ci] ? 1.0 : 0.0), canTrue[ci] != 0, canFalse[ci] != 0);
            }
            if (alwaysTrue > 0) {
                const auto k = static_cast<std::size_t>(alwaysTrue);
                for (std::size_t j = dp.size(); j-- > 0;) dp[j] = j >= k ? dp[j - k] : 0.0;
            }
            if (th > 0) {
                if (saturated && alwaysTrue < th)
                    undecided[g] = 1e300;
                else
                    for (double v : dp) undecided[g] = std::min(1e300, undecided[g] + v);
            }
            const bool t = trueInputs >= th, f = th > 0 && falseInputs >= inputs - th + 1;
            canTrue[g] = gate.negate ? f : t;
            canFalse[g] = gate.negate ? t : f;
        }
        tm.bound = tm.root < 0 ? 1.0 : undecided[static_cast<std::size_t>(tm.root)];
        maxGates = std::max(maxGates, G);
        maxWords = std::max({maxWords, tm.setWords, tm.keyWords});
    }
    nextNontrivial_.assign(static_cast<std::size_t>(k) + 1, k);
    for (int t = k - 1; t >= 0; --t)
        nextNontrivial_[static_cast<std::size_t>(t)] =
            mission.task(t).trueOnEmpty() ? nextNontrivial_[static_cast<std::size_t>(t) + 1] : t;
    value3_.assign(maxGates, 0);
    value2_.assign(maxGates, 0);
    matters_.assign(maxGates, 0);
    key_.assign(maxWords, 0);
    set_.assign(maxWords, 0);
}

bool ResidualModel::canonicalise(TaskModel& tm, const std::uint64_t* set) {
    std::fill(key_.begin(), key_.begin() + static_cast<std::ptrdiff_t>(tm.keyWords), 0);
    if (tm.root < 0) return bitOf(set, tm.rootAtom);  // one atom: unseen is the only residual
    const std::vector<Gate>& gates = tm.task->gates();
    // Bottom up (gates are numbered inputs first): Kleene values for the
    // residual, two-valued ones (unseen = false) for "does the task hold".
    for (int g = 0; g < tm.numGates; ++g) {
        int yes3 = 0, unknown = 0, yes2 = 0;
        for (int i = tm.inputStart[g]; i < tm.inputStart[g + 1]; ++i) {
            const int a = tm.atomInputs[static_cast<std::size_t>(i)];
            if (bitOf(set, a)) {
                ++yes3;
                ++yes2;
            } else if (!tm.forced[static_cast<std::size_t>(a)]) {
                ++unknown;
            }
        }
        for (int i = tm.gateInputStart[g]; i < tm.gateInputStart[g + 1]; ++i) {
            const auto c = static_cast<std::size_t>(tm.gateInputs[static_cast<std::size_t>(i)]);
            yes3 += value3_[c] == 1;
            unknown += value3_[c] == 2;
            yes2 += value2_[c];
        }
        const Gate& gate = gates[static_cast<std::size_t>(g)];
        const int th = gate.threshold;
        std::uint8_t v3 = yes3 >= th ? 1 : (yes3 + unknown < th ? 0 : 2);
        std::uint8_t v2 = yes2 >= th ? 1 : 0;
        if (gate.negate) {
            if (v3 != 2) v3 = static_cast<std::uint8_t>(1 - v3);
            v2 = static_cast<std::uint8_t>(1 - v2);
        }
        value3_[static_cast<std::size_t>(g)] = v3;
        value2_[static_cast<std::size_t>(g)] = v2;
    }
    // Top down: a gate matters when every gate above it is undecided.
    for (int g = tm.numGates - 1; g >= 0; --g) {
        const int p = gates[static_cast<std::size_t>(g)].parent;
        matters_[static_cast<std::size_t>(g)] = g == tm.root || (p >= 0 && matters_[static_cast<std::size_t>(p)] &&
                                                                 value3_[static_cast<std::size_t>(p)] == 2);
    }
    for (int g = 0; g < tm.numGates; ++g) {
        const std::uint64_t code = matters_[static_cast<std::size_t>(g)] ? value3_[static_cast<std::size_t>(g)] : 3;
        key_[static_cast<std::size_t>(g) >> 5] |= code << ((2 * g) & 63);
    }
    const int base = 2 * tm.numGates;
    for (int a = 0; a < tm.numAtoms; ++a)
        if (bitOf(set, a) && atomRelevant(tm, a))
            key_[static_cast<std::size_t>(base + a) >> 6] |= std::uint64_t{1} << ((base + a) & 63);
    return value2_[static_cast<std::size_t>(tm.root)] != 0;
}

bool ResidualModel::atomRelevant(const TaskModel& tm, int a) const noexcept {
    if (tm.root < 0) return true;
    for (const int* g = tm.task->atomGatesBegin(a); g != tm.task->atomGatesEnd(a); ++g)
        if (matters_[static_cast<std::size_t>(*g)] && value3_[static_cast<std::size_t>(*g)] == 2) return true;
    return false;
}

std::uint32_t ResidualModel::targetOf(int t, const std::uint64_t* set) {
    TaskModel& tm = tasks_[static_cast<std::size_t>(t)];
    if (canonicalise(tm, set)) {
        // The site that completes task t does not count for the next task.
        const int next = completedAfter(t);
        if (next == numTasks()) return kGoal;
        const std::uint32_t init = initialOf(next);
        return init == kDead ? kDeadNext : init;
    }
    if (tm.root >= 0 && value3_[static_cast<std::size_t>(tm.root)] == 0) return kDead;
    auto [local, inserted] = tm.keys.insert(key_.data());
    if (!inserted) return tm.globalOf[local];
    // A new residual. Kleene logic is exact for a task without negation; with
    // negation, ask the task whether it can still become true.
    bool alive = tm.root >= 0 || !tm.forced[static_cast<std::size_t>(tm.rootAtom)];
    if (alive && !tm.monotone) {
        std::vector<std::uint8_t> seen(static_cast<std::size_t>(tm.numAtoms));
        for (int a = 0; a < tm.numAtoms; ++a) seen[static_cast<std::size_t>(a)] = bitOf(set, a);
        alive = tm.task->canStillHold(seen, tm.forced);
    }
    tm.reps.insert(tm.reps.end(), set, set + tm.setWords);
    if (!alive) {
        tm.globalOf.push_back(kDead);
        return kDead;
    }
    const auto id = static_cast<std::uint32_t>(info_.size());
    tm.globalOf.push_back(id);
    info_.push_back({static_cast<std::uint32_t>(t), local, kNotYet, kNotYet});
    return id;
}

std::uint32_t ResidualModel::initialOf(int t) {
    TaskModel& tm = tasks_[static_cast<std::size_t>(t)];
    if (tm.initial == kNotYet) {
        std::vector<std::uint64_t> empty(tm.setWords, 0);
        tm.initial = targetOf(t, empty.data());
    }
    return tm.initial;
}

std::uint32_t ResidualModel::initial() {
    const int first = nextNontrivial_[0];
    return first == numTasks() ? kGoal : initialOf(first);
}

std::pair<const ResidualModel::Step*, const ResidualModel::Step*> ResidualModel::steps(std::uint32_t r) {
    if (info_[r].stepsBegin == kNotYet) {
        const int t = static_cast<int>(info_[r].task);
        TaskModel& tm = tasks_[static_cast<std::size_t>(t)];
        std::vector<std::uint64_t> rep(
            tm.reps.begin() + static_cast<std::ptrdiff_t>(info_[r].local * tm.setWords),
            tm.reps.begin() + static_cast<std::ptrdiff_t>((info_[r].local + 1) * tm.setWords));
        canonicalise(tm, rep.data());
        std::vector<int> changing;
        for (int a = 0; a < tm.numAtoms; ++a)
            if (!bitOf(rep.data(), a) && !tm.forced[static_cast<std::size_t>(a)] && atomRelevant(tm, a))
                changing.push_back(a);
        std::vector<Step> out;
        out.reserve(changing.size());
        for (int a : changing) {
            rep[static_cast<std::size_t>(a) >> 6] |= std::uint64_t{1} << (a & 63);
            out.push_back({tm.task->atoms()[static_cast<std::size_t>(a)], targetOf(t, rep.data())});
            rep[static_cast<std::size_t>(a) >> 6] &= ~(std::uint64_t{1} << (a & 63));
        }
        info_[r].stepsBegin = static_cast<std::uint32_t>(steps_.size());
        steps_.insert(steps_.end(), out.begin(), out.end());
        info_[r].stepsEnd = static_cast<std::uint32_t>(steps_.size());
    }
    return {steps_.data() + info_[r].stepsBegin, steps_.data() + info_[r].stepsEnd};
}

std::size_t ResidualModel::clausesOf(const TaskModel& tm, const std::uint64_t* set, int g, std::vector<int>& sites,
                                     std::vector<std::uint32_t>& start) const {
    const Gate& gate = tm.task->gates()[static_cast<std::size_t>(g)];
    if (value3_[static_cast<std::size_t>(g)] != 2 || gate.negate) return 0;
    int yes = 0, undecided = 0;
    for (int i = tm.inputStart[g]; i < tm.inputStart[g + 1]; ++i) {
        const int a = tm.atomInputs[static_cast<std::size_t>(i)];
        if (bitOf(set, a))
            ++yes;
        else if (!tm.forced[static_cast<std::size_t>(a)])
            ++undecided;
    }
    for (int i = tm.gateInputStart[g]; i < tm.gateInputStart[g + 1]; ++i) {
        const std::uint8_t v = value3_[static_cast<std::size_t>(tm.gateInputs[static_cast<std::size_t>(i)])];
        yes += v == 1;
        undecided += v == 2;
    }
    auto unseen = [&](int a) { return !bitOf(set, a) && !tm.forced[static_cast<std::size_t>(a)]; };
    if (gate.threshold - yes >= undecided) {
        // Every undecided input must become true: all their clauses hold.
        std::size_t n = 0;
        for (int i = tm.inputStart[g]; i < tm.inputStart[g + 1]; ++i) {
            const int a = tm.atomInputs[static_cast<std::size_t>(i)];
            if (!unseen(a)) continue;
            sites.push_back(a);
            start.push_back(static_cast<std::uint32_t>(sites.size()));
            ++n;
        }
        for (int i = tm.gateInputStart[g]; i < tm.gateInputStart[g + 1]; ++i) {
            const int c = tm.gateInputs[static_cast<std::size_t>(i)];
            if (value3_[static_cast<std::size_t>(c)] == 2) n += clausesOf(tm, set, c, sites, start);
        }
        return n;
    }
    // Some undecided input must become true: the union of one clause of each
    // (its smallest) is hit. None when some input has no clause.
    std::vector<int> all;
    for (int i = tm.inputStart[g]; i < tm.inputStart[g + 1]; ++i) {
        const int a = tm.atomInputs[static_cast<std::size_t>(i)];
        if (unseen(a)) all.push_back(a);
    }
    for (int i = tm.gateInputStart[g]; i < tm.gateInputStart[g + 1]; ++i) {
        const int c = tm.gateInputs[static_cast<std::size_t>(i)];
        if (value3_[static_cast<std::size_t>(c)] != 2) continue;
        std::vector<int> inner;
        std::vector<std::uint32_t> innerStart{0};
        const std::size_t n = clausesOf(tm, set, c, inner, innerStart);
        if (n == 0) return 0;
        std::size_t best = 0;
        for (std::size_t k = 1; k < n; ++k)
            if (innerStart[k + 1] - innerStart[k] < innerStart[best + 1] - innerStart[best]) best = k;
        all.insert(all.end(), inner.begin() + innerStart[best], inner.begin() + innerStart[best + 1]);
    }
    sites.insert(sites.end(), all.begin(), all.end());
    start.push_back(static_cast<std::uint32_t>(sites.size()));
    return 1;
}

ResidualModel::Necessary ResidualModel::necessary(std::uint32_t r) {
    const int t = static_cast<int>(info_[r].task);
    TaskModel& tm = tasks_[static_cast<std::size_t>(t)];
    std::vector<std::uint64_t> rep(tm.reps.begin() + static_cast<std::ptrdiff_t>(info_[r].local * tm.setWords),
                                   tm.reps.begin() + static_cast<std::ptrdiff_t>((info_[r].local + 1) * tm.setWords));
    canonicalise(tm, rep.data());
    std::vector<int> local;
    std::vector<std::uint32_t> start{0};
    if (tm.root < 0) {
        local.push_back(tm.rootAtom);
        start.push_back(1);
    } else {
        clausesOf(tm, rep.data(), tm.root, local, start);
    }
    // To sites, each clause sorted and without repeats; the clauses sorted
    // (by size, then sites) and without repeats.
    const std::vector<int>& atoms = tm.task->atoms();
    std::vector<int> sites;
    std::vector<std::uint32_t> begin, size;
    for (std::size_t c = 0; c + 1 < start.size(); ++c) {
        const auto b = static_cast<std::ptrdiff_t>(sites.size());
        for (std::uint32_t i = start[c]; i < start[c + 1]; ++i)
            sites.push_back(atoms[static_cast<std::size_t>(local[i])]);
        std::sort(sites.begin() + b, sites.end());
        sites.erase(std::unique(sites.begin() + b, sites.end()), sites.end());
        begin.push_back(static_cast<std::uint32_t>(b));
        size.push_back(static_cast<std::uint32_t>(sites.size() - static_cast<std::size_t>(b)));
    }
    std::vector<std::uint32_t> order(begin.size());
    for (std::size_t c = 0; c < order.size(); ++c) order[c] = static_cast<std::uint32_t>(c);
    auto less = [&](std::uint32_t x, std::uint32_t y) {
        if (size[x] != size[y]) return size[x] < size[y];
        return std::lexicographical_compare(sites.begin() + begin[x], sites.begin() + begin[x] + size[x],
                                            sites.begin() + begin[y], sites.begin() + begin[y] + size[y]);
    };
    std::sort(order.begin(), order.end(), less);
    Necessary n;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint32_t c = order[k];
        if (k > 0 && !less(order[k - 1], c)) continue;  // equal to the previous one
        n.sites.insert(n.sites.end(), sites.begin() + begin[c], sites.begin() + begin[c] + size[c]);
        n.start.push_back(static_cast<std::uint32_t>(n.sites.size()));
    }
    for (int a = 0; a < tm.numAtoms; ++a)
        if (!bitOf(rep.data(), a) && !tm.forced[static_cast<std::size_t>(a)] && atomRelevant(tm, a))
            n.changing.push_back(atoms[static_cast<std::size_t>(a)]);
    return n;
}

bool ResidualModel::enumerate(std::uint64_t cap) {
    const std::uint32_t first = initial();
    if (first == kGoal || first == kDead) return true;
    for (std::size_t r = 0; r < info_.size(); ++r) {
        if (info_.size() > cap) return false;
        steps(static_cast<std::uint32_t>(r));
    }
    return info_.size() <= cap;
}

std::uint32_t ResidualModel::residualOf(int t, const std::vector<std::uint8_t>& seen) {
    TaskModel& tm = tasks_[static_cast<std::size_t>(t)];
    std::vector<std::uint64_t> set(tm.setWords, 0);
    for (int a = 0; a < tm.numAtoms; ++a)
        if (seen[static_cast<std::size_t>(a)]) set[static_cast<std::size_t>(a) >> 6] |= std::uint64_t{1} << (a & 63);
    return targetOf(t, set.data());
}

std::size_t ResidualModel::bytes() const noexcept {
    std::size_t b = info_.capacity() * sizeof(Info) + steps_.capacity() * sizeof(Step);
    for (const TaskModel& tm : tasks_)
        b += tm.keys.bytes() + tm.reps.capacity() * sizeof(std::uint64_t) +
             tm.globalOf.capacity() * sizeof(std::uint32_t);
    return b;
}

}  // namespace missionplan::detail
