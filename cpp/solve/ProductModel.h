#pragma once
// Private to the exact solvers: the product state of the spec's satisfaction
// rule (last position, current task, atoms of the current task seen in the
// current segment) packed into 1 + W 64-bit words, and the move that applies
// one visit to it exactly as the incremental verifier does.
//
// Word 0 holds (position + 1) << 32 | task (position -1 is the start); words
// 1..W are the bitset of seen local atoms of the current task (W >= 1 words,
// so tasks with any number of atoms fit).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mission/Mission.h"
#include "solve/KeyTable.h"

namespace missionplan::detail {

class ProductModel {
public:
    /// What a visit did to the state.
    enum class Visit { Dead, Same, Changed };

    explicit ProductModel(const Mission& mission) : mission_(&mission), cache_(1) {
        const int k = mission.numTasks();
        std::size_t maxAtoms = 0;
        std::size_t maxProgram = 1;
        satisfiable_.resize(static_cast<std::size_t>(k));
        monotone_.resize(static_cast<std::size_t>(k));
        forced_.resize(static_cast<std::size_t>(k));
        for (int t = 0; t < k; ++t) {
            const Task& task = mission.task(t);
            maxAtoms = std::max(maxAtoms, static_cast<std::size_t>(task.numAtoms()));
            maxProgram = std::max(maxProgram, task.program().size() + 1);
            forced_[static_cast<std::size_t>(t)] = mission.forcedFalse(t);
            satisfiable_[static_cast<std::size_t>(t)] = task.satisfiable(forced_[static_cast<std::size_t>(t)]);
            // Without negation the task is monotone in the seen set: once it
            // is satisfiable from the empty set, it stays reachable from any
            // set of visited (hence not avoided) atoms.
            monotone_[static_cast<std::size_t>(t)] = std::none_of(task.program().begin(), task.program().end(),
                                                                  [](const Instr& in) { return in.op == Op::Not; });
        }
        setWords_ = std::max<std::size_t>(1, (maxAtoms + 63) / 64);
        cache_ = KeyTable(1 + setWords_);
        stack_.assign(maxProgram, 0);
        cacheKey_.assign(1 + setWords_, 0);
        firstTask_ = skipTrivial(0);
    }

    std::size_t keyWords() const noexcept { return 1 + setWords_; }
    int numTasks() const noexcept { return mission_->numTasks(); }

    static int position(const std::uint64_t* key) noexcept { return static_cast<int>(key[0] >> 32) - 1; }
    static int task(const std::uint64_t* key) noexcept { return static_cast<int>(static_cast<std::uint32_t>(key[0])); }

    /// The state before any visit; false when it is already dead (the first
    /// task that does not hold on the empty segment can never hold).
    bool initial(std::uint64_t* key) const noexcept {
        std::fill(key, key + keyWords(), 0);
        key[0] = static_cast<std::uint32_t>(firstTask_);
        return firstTask_ == numTasks() || satisfiable_[static_cast<std::size_t>(firstTask_)];
    }

    /// Applies a visit to `site` (never an avoided one) to `key`, in place:
    /// the spec's rule, as in the incremental verifier. Dead means the
    /// current task can no longer become true, so no valid plan extends it.
    Visit visit(std::uint64_t* key, int site) {
        const int t = task(key);
        const auto pos = static_cast<std::uint64_t>(static_cast<std::uint32_t>(site + 1)) << 32;
        key[0] = pos | static_cast<std::uint32_t>(t);
        const int li = mission_->localAtom(t, site);
        if (li < 0) return Visit::Same;
        std::uint64_t* set = key + 1;
        const std::uint64_t bit = std::uint64_t{1} << (li & 63);
        std::uint64_t& word = set[li >> 6];
        if (word & bit) return Visit::Same;
        word |= bit;
        if (holds(t, set)) {
            // The site that completes task t does not count for task t+1.
            const int next = skipTrivial(t + 1);
            std::fill(set, set + setWords_, 0);
            key[0] = pos | static_cast<std::uint32_t>(next);
            if (next < numTasks() && !satisfiable_[static_cast<std::size_t>(next)]) return Visit::Dead;
            return Visit::Changed;
        }
        if (!monotone_[static_cast<std::size_t>(t)] && !canStillHold(t, set)) return Visit::Dead;
        return Visit::Changed;
    }

    /// Bytes held by the dead-state cache.
    std::size_t bytes() const noexcept { return cache_.bytes() + cacheValue_.capacity(); }

private:
    int skipTrivial(int t) const noexcept {
        while (t < numTasks() && mission_->task(t).trueOnEmpty()) ++t;
        return t;
    }

    // The task's one postfix interpreter, reading atoms straight from the bitset.
    bool holds(int t, const std::uint64_t* set) noexcept {
        return mission_->task(t).evaluateWith([set](int a) noexcept { return ((set[a >> 6] >> (a & 63)) & 1) != 0; },
                                              stack_.data());
    }

    // Task::canStillHold, cached per (task, seen set): many positions share one.
    bool canStillHold(int t, const std::uint64_t* set) {
        cacheKey_[0] = static_cast<std::uint32_t>(t);
        std::copy(set, set + setWords_, cacheKey_.begin() + 1);
        auto [id, inserted] = cache_.insert(cacheKey_.data());
        if (!inserted) return cacheValue_[id] != 0;
        const Task& task = mission_->task(t);
        std::vector<std::uint8_t> seen(static_cast<std::size_t>(task.numAtoms()));
        for (std::size_t i = 0; i < seen.size(); ++i) seen[i] = (set[i >> 6] >> (i & 63)) & 1;
        const bool alive = task.canStillHold(seen, forced_[static_cast<std::size_t>(t)]);
        cacheValue_.push_back(alive ? 1 : 0);
        return alive;
    }

    const Mission* mission_;
    std::size_t setWords_ = 1;
    int firstTask_ = 0;
    std::vector<std::uint8_t> satisfiable_;
    std::vector<std::uint8_t> monotone_;
    std::vector<std::vector<std::uint8_t>> forced_;
    std::vector<std::uint8_t> stack_;
    std::vector<std::uint64_t> cacheKey_;
    KeyTable cache_;
    std::vector<std::uint8_t> cacheValue_;
};

}  // namespace missionplan::detail
