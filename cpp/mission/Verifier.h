#pragma once
// The spec's satisfaction rule, evaluated incrementally: the atoms seen in the
// current segment are kept, and a task is re-evaluated only when a new atom of
// it appears. O(|t| + sum_i |phi_i| * |atoms(phi_i)|).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"
#include "mission/TaskCircuit.h"

namespace missionplan {

/// What the verifier found for a plan.
struct Verification {
    /// v_k is finite and no avoided site occurs up to v_k.
    bool valid = false;
    /// Valid: the cost of the trimmed plan. Invalid: the cost of the prefix up
    /// to the position where the last completed task finished (the progress
    /// made), which ranks invalid plans with equal progress.
    double cost = 0.0;
    /// Tasks completed in order, counting only those finished before any visit
    /// to an avoided site.
    int tasksCompleted = 0;
    /// Valid: v_k, the trimmed length. Invalid: v_{tasksCompleted}.
    std::size_t length = 0;
    /// An avoided site was visited before the mission was done.
    bool visitedAvoided = false;
    /// v_i for each task (1-based plan positions, 0 = done before any visit),
    /// -1 for infinity or for tasks not counted as completed.
    std::vector<long> completion;
};

/// Incremental verifier. Holds scratch buffers, so one instance per thread.
class Verifier {
public:
    Verifier(const Mission& mission, const CostMatrix& costs);

    /// Verifies plan[0..len) repeated `repeats` times (the genome decoding of
    /// the spec uses 1, 2 and 3). Fills `completion` only when asked.
    void verify(const int* plan, std::size_t len, Verification& out, int repeats = 1, bool recordCompletion = true);

    Verification verify(const std::vector<int>& plan, int repeats = 1) {
        Verification v;
        verify(plan.data(), plan.size(), v, repeats, true);
        return v;
    }

    const Mission& mission() const noexcept { return *mission_; }
    const CostMatrix& costs() const noexcept { return *costs_; }

private:
    const Mission* mission_;
    const CostMatrix* costs_;
    TaskCircuit circuit_;  // the current task's segment
};

/// The paper's Algorithm 2, implemented directly: for each task, re-check
/// every prefix of the remaining plan from scratch. O(|t|^2 |phi|). Kept as the
/// reference the incremental verifier is tested and benchmarked against.
Verification verifyReference(const Mission& mission, const CostMatrix& costs, const std::vector<int>& plan);

}  // namespace missionplan
