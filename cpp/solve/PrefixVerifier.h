#pragma once
// Incremental re-verification for local search. A reference plan (valid,
// trimmed) is read once; its task completion positions and prefix costs are
// kept. A candidate that equals the reference before position `first` and,
// shifted by `shift` = (candidate length - reference length), after position
// `last`, is verified by restarting from the start of the segment holding
// `first` (where nothing is seen yet: the state there is just a task index)
// and stopping as soon as the candidate completes a task, beyond `last`, at
// the same place the reference did: from there on both behave alike. A move
// inside one segment of a mission of small tasks thus costs O(segment), not
// O(plan); the answer is always the Verifier's.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"
#include "mission/TaskCircuit.h"

namespace missionplan {

class PrefixVerifier {
public:
    PrefixVerifier(const Mission& mission, const CostMatrix& costs);

    /// Reads the reference plan (valid and trimmed). Returns its cost.
    double reset(const std::vector<int>& plan);

    /// Verifies candidate[0..len) as described above. On a valid candidate
    /// sets `cost` and `length` (the trimmed ones) and returns true.
    bool verify(const int* candidate, std::size_t len, std::size_t first, long last, double& cost, std::size_t& length);

    /// For a candidate that only permutes reference positions [first, last]
    /// (len = the reference's length) and that the caller knows to be valid
    /// with the same task completions (LocalSearch: a reordering inside one
    /// segment of a conjunction of sites): its cost, in O(last - first).
    double permutedCost(const int* cand, std::size_t first, std::size_t last) const;
    /// Makes such a candidate the reference, in O(last - first) plus one
    /// pass of additions (its completions are the reference's).
    void adoptPermutation(const int* cand, std::size_t first, std::size_t last);

    /// End of task t's segment in the reference (v_t, a count of positions).
    long completion(int t) const noexcept { return completion_[static_cast<std::size_t>(t)]; }
    /// Task whose segment holds reference position i.
    int owner(std::size_t i) const noexcept { return owner_[i]; }

private:
    /// First task index >= t that is not true on the empty segment.
    int skipTrivial(int t) const noexcept;

    const Mission* mission_;
    const CostMatrix* costs_;
    TaskCircuit circuit_;
    std::vector<int> ref_;
    std::vector<long> completion_;       // per task: v_t of the reference
    std::vector<int> owner_;             // per position: its task
    std::vector<double> prefix_;         // prefix_[q]: cost of S, ref[0..q)
    std::vector<std::size_t> segStart_;  // per task: where its segment starts
};

}  // namespace missionplan
