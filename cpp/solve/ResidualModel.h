#pragma once
// Private to the exact solver (and solve="auto"'s size estimate): the residual
// formulas of a mission's tasks, interned to dense ids, and the visits that
// change them.
//
// The residual of task t after the atoms S were seen in the current segment
// is the task progressed by S and simplified. It is computed on the task's
// gate circuit with three-valued (Kleene) logic, where a seen atom is true, a
// globally avoided one false and any other unknown: a gate whose value is
// known whatever is seen next is *decided* (a satisfied `|` group, a negation
// whose atom was seen, an `atleast` with k true inputs), and a gate *matters*
// when every gate above it is undecided. The canonical key holds the value of
// each gate that matters and, for each atom that still feeds an undecided
// gate that matters, whether it was seen. Two seen sets with one key have the
// same future (the key is a congruence: what a visit does to it depends on the
// key alone), so keying the search by it stays exact while the state space
// shrinks from 2^atoms to the number of distinct residuals (2^m for an AND of
// m OR-groups).
//
// A visit changes the residual exactly when its atom still feeds an undecided
// gate that matters and was not seen; every other visit only moves the robot.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mission/Mission.h"
#include "solve/KeyTable.h"

namespace missionplan::detail {

class ResidualModel {
public:
    /// Step targets that are not residual ids.
    static constexpr std::uint32_t kGoal = 0xFFFFFFFDu;      ///< the visit completes the last task
    static constexpr std::uint32_t kDeadNext = 0xFFFFFFFEu;  ///< completes the task; the next can never hold
    static constexpr std::uint32_t kDead = 0xFFFFFFFFu;      ///< the task can never hold after this visit

    /// A visit that changes residual r: to `site`, giving residual `target`
    /// (of the same task, or the first residual of the next task that does
    /// not hold on the empty segment), or one of the sentinels above.
    struct Step {
        int site;
        std::uint32_t target;
    };

    explicit ResidualModel(const Mission& mission);

    int numTasks() const noexcept { return static_cast<int>(tasks_.size()); }
    /// The mission the residuals are of.
    const Mission& mission() const noexcept { return *mission_; }

    /// The residual before any visit, or kGoal (every task holds on the empty
    /// segment) or kDead (the first task that does not can never hold).
    std::uint32_t initial();
    /// The first residual of task t, a task that does not hold on the empty
    /// segment (interning it), or kDead when it can never hold.
    std::uint32_t initialOf(int t);

    /// Tasks completed when residual r is current (kGoal: all of them).
    int task(std::uint32_t r) const noexcept { return r == kGoal ? numTasks() : static_cast<int>(info_[r].task); }
    /// The tasks completed once task t is done (the trivially true tasks
    /// after it count as done at once).
    int completedAfter(int t) const noexcept { return nextNontrivial_[static_cast<std::size_t>(t) + 1]; }

    /// The visits that change residual r, in the order of the task's atoms;
    /// computed on first use and cached. Valid until the next call.
    std::pair<const Step*, const Step*> steps(std::uint32_t r);

    /// What every completion of residual r (of task t) in the rest of task
    /// t's segment necessarily visits, for the exact solver's lower bound:
    /// `clauses` (CSR: clause i is sites[start[i] .. start[i + 1])) such that
    /// every sequence of visits that makes the task hold visits at least one
    /// site of each clause, and `changing`, the sites whose visit changes r
    /// (the visit that completes the task is one of them: a later residual's
    /// changing sites are a subset of these, since Kleene values only get
    /// decided as atoms are seen). Derived from the circuit under the
    /// residual's Kleene values, conservatively: an undecided gate needing
    /// all its undecided inputs gives all their clauses; one needing fewer
    /// (an OR, an atleast) gives the union of one clause per undecided input
    /// (none when some input could become true without a visit); a negated
    /// gate or a decided one gives none.
    struct Necessary {
        std::vector<int> sites;
        std::vector<std::uint32_t> start{0};
        std::vector<int> changing;
    };
    Necessary necessary(std::uint32_t r);

    /// Residuals interned so far.
    std::size_t size() const noexcept { return info_.size(); }
    /// Residuals of task t interned so far.
    std::size_t size(int t) const noexcept { return tasks_[static_cast<std::size_t>(t)].globalOf.size(); }

    /// Interns every residual reachable from initial(), stopping once more
    /// than `cap` are known. Returns whether all were found (then size(t) is
    /// the exact number of residuals of each task).
    bool enumerate(std::uint64_t cap);

    /// An upper bound on the residuals of task t, from the circuit's shape
    /// alone (exact for an AND of OR-groups and for atleast over atoms): a
    /// gate of threshold k is undecided in at most the sum over the sets T of
    /// fewer than k inputs that are true of the product, over the other
    /// inputs, of their undecided states plus one for "false".
    double residualBound(int t) const noexcept { return tasks_[static_cast<std::size_t>(t)].bound; }

    /// Bytes held.
    std::size_t bytes() const noexcept;

    /// For tests: the residual id of task t after exactly the local atoms
    /// `seen` were seen (interning it), or kDead / kGoal-free sentinels as
    /// for a step. A seen set on which the task already holds gives kGoal.
    std::uint32_t residualOf(int t, const std::vector<std::uint8_t>& seen);

private:
    struct Info {
        std::uint32_t task;
        std::uint32_t local;
        std::uint32_t stepsBegin;  // kNotYet until computed
        std::uint32_t stepsEnd;
    };
    static constexpr std::uint32_t kNotYet = 0xFFFFFFFFu;

    // One task's circuit, in the form the canonicalisation walks, and its
    // interned residuals.
    struct TaskModel {
        const Task* task = nullptr;
        int numAtoms = 0;
        int numGates = 0;
        int root = -1;  // root gate, or -1 when the task is one atom
        int rootAtom = -1;
        bool monotone = true;
        std::size_t setWords = 1;  // words of a seen set
        std::size_t keyWords = 1;  // words of a canonical key
        std::vector<std::uint8_t> forced;
        std::vector<int> inputStart;  // per gate: its atom inputs, then its gate inputs
        std::vector<int> atomInputs;
        std::vector<int> gateInputStart;
        std::vector<int> gateInputs;
        KeyTable keys{1};
        std::vector<std::uint64_t> reps;  // a seen set per local residual
        std::vector<std::uint32_t> globalOf;
        std::uint32_t initial = kNotYet;  // global id, or kDead
        double bound = 1.0;
    };

    // Evaluates task t on the seen set `set`: fills value3_/value2_/matters_
    // and the key; returns whether the task holds (two-valued, unseen false).
    bool canonicalise(TaskModel& tm, const std::uint64_t* set);
    // The target of a visit that leaves seen set `set` in task t.
    std::uint32_t targetOf(int t, const std::uint64_t* set);
    // The necessary clauses of gate g (after canonicalise), appended as lists
    // of task-local atoms to (sites, start) (CSR: start holds each clause's
    // end); returns how many.
    std::size_t clausesOf(const TaskModel& tm, const std::uint64_t* set, int g, std::vector<int>& sites,
                          std::vector<std::uint32_t>& start) const;
    bool atomRelevant(const TaskModel& tm, int a) const noexcept;

    const Mission* mission_;
    std::vector<TaskModel> tasks_;
    std::vector<int> nextNontrivial_;  // per t in 0..k: first task >= t not true on the empty segment
    std::vector<Info> info_;
    std::vector<Step> steps_;
    // Scratch for canonicalise.
    std::vector<std::uint8_t> value3_, value2_, matters_;
    std::vector<std::uint64_t> key_, set_;
};

}  // namespace missionplan::detail
