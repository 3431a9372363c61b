#pragma once
// What is left of a mission after a prefix of visits (Mission::restAfter).

#include <string>
#include <vector>

#include "mission/Formula.h"

namespace missionplan {

/// The rest of a mission after the robot visited t(1..m), by the spec's
/// satisfaction rule: the tasks completed so far are dropped; the current
/// task (the first not completed) keeps the atoms seen since the previous
/// task was completed, folded in as true (Formula::residual); the later
/// tasks are unchanged (constants folded). Satisfying the rest after t(1..m)
/// is the same as t(1..m) followed by the rest satisfying the mission.
struct MissionRest {
    /// Index of the current task = the number of tasks completed (the
    /// mission's number of tasks when every task is done).
    int current = 0;
    /// Sites of the current task visited since the previous task was
    /// completed, ascending. (All visits after that point count, also those
    /// after a visit to an avoided site, which ends the mission's
    /// completions but not this set.)
    std::vector<int> seen;
    /// The current task's residual formula (empty when done).
    Formula residual;
    /// The tasks after the current one.
    std::vector<Formula> remaining;
    /// Every task is completed (then residual and remaining are empty).
    bool done = false;

    /// The current task, or a later one, can no longer be made true.
    bool impossible() const noexcept {
        if (done) return false;
        if (residual.isFalse()) return true;
        for (const Formula& f : remaining)
            if (f.isFalse()) return true;
        return false;
    }
    /// The rest as a mission text, tasks separated by " ; " (those already
    /// true left out), or "" when nothing is left (done, or every task true)
    /// or the rest is impossible().
    std::string text(const std::vector<std::string>& siteNames) const;
};

}  // namespace missionplan
