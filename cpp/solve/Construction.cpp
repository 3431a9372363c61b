#include "solve/Construction.h"

#include <algorithm>
#include <limits>

namespace missionplan {

Construction::Construction(const Mission& mission, const CostMatrix& costs) : mission_(&mission), costs_(&costs) {
    std::size_t maxAtoms = 0, maxGates = 0;
    for (int t = 0; t < mission.numTasks(); ++t) {
        const Task& task = mission.task(t);
        maxAtoms = std::max(maxAtoms, static_cast<std::size_t>(task.numAtoms()));
        maxGates = std::max(maxGates, task.gates().size());
        bool mono = true;
        for (const Instr& in : task.program()) mono = mono && in.op != Op::Not;
        monotone_.push_back(mono);
        forcedFalse_.push_back(mission.forcedFalse(t));
    }
    circuit_.reserve(maxAtoms, maxGates);
}

int Construction::scan(std::vector<int>& plan, std::vector<int>& owner) {
    const Mission& m = *mission_;
    const int k = m.numTasks();
    int t = 0;
    auto skipTrivial = [&] {
        while (t < k && m.task(t).trueOnEmpty()) ++t;
        if (t < k) circuit_.reset(m.task(t));
    };
    skipTrivial();
    segmentStart_ = 0;
    for (std::size_t p = 0; p < plan.size() && t < k;) {
        const int s = plan[p];
        if (m.isAvoided(s)) {  // never inserted; dropped if a caller put one in
            plan.erase(plan.begin() + static_cast<std::ptrdiff_t>(p));
            owner.erase(owner.begin() + static_cast<std::ptrdiff_t>(p));
            continue;
        }
        const int li = m.localAtom(t, s);
        ++p;
        if (li >= 0 && !circuit_.seen(li) && circuit_.see(li)) {
            ++t;
            segmentStart_ = p;
            skipTrivial();
        }
    }
    if (t == k) {
        plan.resize(segmentStart_);
        owner.resize(segmentStart_);
    }
    return t;
}

bool Construction::stillPossible(int t, int extraAtom) const {
    const Task& task = mission_->task(t);
    seenScratch_.assign(static_cast<std::size_t>(task.numAtoms()), 0);
    for (int a : circuit_.touched()) seenScratch_[static_cast<std::size_t>(a)] = 1;
    if (extraAtom >= 0) seenScratch_[static_cast<std::size_t>(extraAtom)] = 1;
    return task.canStillHold(seenScratch_, forcedFalse_[static_cast<std::size_t>(t)]);
}

bool Construction::repair(std::vector<int>& plan, std::vector<int>& owner, Rng& rng, double noise, Deadline* deadline) {
    return insert(plan, owner, &rng, noise, deadline);
}

// rng == nullptr: buildFast's rule (only the end of the segment, no noise).
bool Construction::insert(std::vector<int>& plan, std::vector<int>& owner, Rng* rng, double noise, Deadline* deadline) {
    const Mission& m = *mission_;
    const CostMatrix& c = *costs_;
    const int k = m.numTasks();
    owner.resize(plan.size(), k - 1);
    // Each round inserts one site for the first unfinished task (or cuts a
    // hopeless tail). Insertions never spoil a task, so this ends; the cap
    // only guards against a formula the greedy rules do not foresee.
    std::size_t totalAtoms = 0;
    for (const Task& task : m.tasks()) totalAtoms += static_cast<std::size_t>(task.numAtoms());
    const std::size_t maxRounds = plan.size() + 4 * totalAtoms + 16;
    const bool nearOnly = cand_ != nullptr && rng != nullptr;
    const bool incremental = cand_ != nullptr;  // (the fast build's rounds too)
    // With candidates, a round that inserted a site for a task without
    // negations and did not finish it leaves the next round's reading known:
    // the same task, segment and circuit (with the site seen), the window one
    // longer. The rescan (O(plan length) per round) is then skipped; the
    // rounds choose exactly as with it.
    bool resume = false;
    int t = 0;
    std::size_t hi = 0;
    for (std::size_t round = 0;; ++round) {
        if (round > maxRounds) {
            scan(plan, owner);
            return false;
        }
        if (!resume) t = scan(plan, owner);
        if (t == k) return true;
        const Task& task = m.task(t);
        const std::size_t b = segmentStart_;
        const bool mono = monotone_[static_cast<std::size_t>(t)] != 0;
        if (!mono && !stillPossible(t, -1)) {
            // A negated site later in the plan spoils the task: cut the plan
            // where the task's segment first became hopeless.
            circuit_.reset(task);
            std::size_t cut = b;
            for (; cut < plan.size(); ++cut) {
                const int li = m.localAtom(t, plan[cut]);
                if (li < 0 || circuit_.seen(li)) continue;
                circuit_.see(li);
                if (!stillPossible(t, -1)) break;
            }
            plan.resize(cut);
            owner.resize(cut);
            continue;
        }
        // Where sites for task t may go: from the segment's start up to just
        // after the last position that worked for task t or earlier.
        if (!resume) {
            hi = b;
            for (std::size_t q = b; q < plan.size(); ++q)
                if (owner[q] <= t) hi = q + 1;
            if (incremental) {
                open_.clear();
                for (int a = 0; a < task.numAtoms(); ++a)
                    if (!m.isAvoided(task.atoms()[static_cast<std::size_t>(a)]) && !circuit_.seen(a))
                        open_.push_back(a);
            }
        }
        const bool resumed = resume;
        resume = false;
        int bestAtom = -1;
        std::size_t bestPos = 0;
        double bestKey = std::numeric_limits<double>::infinity();
        if (nearOnly && !resumed) {
            // A position of each site in the plan (the first, for a site
            // visited more than once: candidates only say where to try).
            posOf_.assign(static_cast<std::size_t>(c.numSites()), -1);
            for (std::size_t q = plan.size(); q-- > 0;) posOf_[static_cast<std::size_t>(plan[q])] = static_cast<int>(q);
        }
        for (int pass = 0; pass < 2 && bestAtom < 0; ++pass) {
            // First only atoms that help; if none does (an odd formula), any
            // atom after which the task can still hold.
            const int count = incremental ? static_cast<int>(open_.size()) : task.numAtoms();
            for (int z = 0; z < count; ++z) {
                const int a = incremental ? open_[static_cast<std::size_t>(z)] : z;
                const int site = task.atoms()[static_cast<std::size_t>(a)];
                if (m.isAvoided(site) || circuit_.seen(a)) continue;
                if (pass == 0 && !circuit_.useful(a)) continue;
                if ((!mono || pass == 1) && !stillPossible(t, a)) continue;
                double best = std::numeric_limits<double>::infinity();
                std::size_t pos = b;
                const auto consider = [&](std::size_t q) {
                    const int prev = q == 0 ? -1 : plan[q - 1];
                    double d = c.leg(prev, site);
                    if (q < plan.size()) d += c.at(site, plan[q]) - c.leg(prev, plan[q]);
                    if (d < best || (d == best && q < pos)) {
                        best = d;
                        pos = q;
                    }
                };
                if (nearOnly) {
                    if (tick(deadline, 2 * static_cast<std::uint64_t>(cand_->k()) + 2)) return false;
                    consider(b);
                    consider(hi);
                    const int* near = cand_->of(site);
                    for (int z = 0; z < cand_->count(site); ++z) {
                        const int j = posOf_[static_cast<std::size_t>(near[z])];
                        if (j < 0) continue;
                        const std::size_t J = static_cast<std::size_t>(j);
                        if (J >= b && J <= hi) consider(J);
                        if (J + 1 >= b && J + 1 <= hi) consider(J + 1);
                    }
                } else {
                    if (tick(deadline, hi - b + 1)) return false;
                    for (std::size_t q = rng ? b : hi; q <= hi; ++q) consider(q);
                }
                const double key = noise > 0.0 ? best * (1.0 + noise * rng->uniform()) : best;
                if (key < bestKey) {
                    bestKey = key;
                    bestAtom = site;
                    bestPos = pos;
                }
            }
        }
        if (bestAtom < 0) return false;  // the task cannot be done (unsatisfiable)
        plan.insert(plan.begin() + static_cast<std::ptrdiff_t>(bestPos), bestAtom);
        owner.insert(owner.begin() + static_cast<std::ptrdiff_t>(bestPos), t);
        ++insertions_;
        if (incremental && mono) {
            const int li = m.localAtom(t, bestAtom);
            const auto it = std::find(open_.begin(), open_.end(), li);
            if (li >= 0 && it != open_.end() && !circuit_.seen(li) && !circuit_.see(li)) {
                resume = true;
                ++hi;
                open_.erase(it);
                if (nearOnly) {
                    // The positions after the insertion moved by one.
                    for (std::size_t q = plan.size(); q-- > bestPos + 1;) {
                        int& at = posOf_[static_cast<std::size_t>(plan[q])];
                        if (at >= static_cast<int>(bestPos)) at = static_cast<int>(q);
                    }
                    int& at = posOf_[static_cast<std::size_t>(bestAtom)];
                    if (at < 0 || at > static_cast<int>(bestPos)) at = static_cast<int>(bestPos);
                }
            }
        }
    }
}

bool Construction::build(std::vector<int>& plan, Rng& rng, double noise, Deadline* deadline) {
    plan.clear();
    std::vector<int> owner;
    return repair(plan, owner, rng, noise, deadline);
}

bool Construction::buildFast(std::vector<int>& plan) {
    plan.clear();
    std::vector<int> owner;
    return insert(plan, owner, nullptr, 0.0, nullptr);
}

void Construction::owners(const std::vector<int>& plan, std::vector<int>& owner) {
    const Mission& m = *mission_;
    const int k = m.numTasks();
    owner.assign(plan.size(), k - 1);
    int t = 0;
    auto skipTrivial = [&] {
        while (t < k && m.task(t).trueOnEmpty()) ++t;
        if (t < k) circuit_.reset(m.task(t));
    };
    skipTrivial();
    for (std::size_t p = 0; p < plan.size(); ++p) {
        owner[p] = std::min(t, k - 1);
        if (t >= k) continue;
        const int li = m.localAtom(t, plan[p]);
        if (li >= 0 && !circuit_.seen(li) && circuit_.see(li)) {
            ++t;
            skipTrivial();
        }
    }
}

}  // namespace missionplan
