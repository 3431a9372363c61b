#pragma once
// A mission: a sequence of tasks done in order, plus globally avoided sites.

#include <cstdint>
#include <string>
#include <vector>

#include "mission/MissionRest.h"
#include "mission/Task.h"

namespace missionplan {

class Mission {
public:
    Mission() = default;
    /// `avoid` holds site indices the robot must never visit (spec: global
    /// avoidance). `siteNames` are all the problem's sites, by index.
    Mission(std::vector<Task> tasks, std::vector<int> avoid, std::vector<std::string> siteNames,
            std::vector<std::string> warnings = {});

    int numTasks() const noexcept { return static_cast<int>(tasks_.size()); }
    const Task& task(int i) const { return tasks_[static_cast<std::size_t>(i)]; }
    const std::vector<Task>& tasks() const noexcept { return tasks_; }
    int numSites() const noexcept { return static_cast<int>(siteNames_.size()); }
    const std::vector<std::string>& siteNames() const noexcept { return siteNames_; }

    const std::vector<int>& avoid() const noexcept { return avoid_; }
    bool isAvoided(int site) const noexcept { return avoidMask_[static_cast<std::size_t>(site)] != 0; }

    /// Local atom index of `site` in task `t`, or -1 when the task does not name it.
    int localAtom(int t, int site) const noexcept {
        return atomIndex_[static_cast<std::size_t>(t) * siteNames_.size() + static_cast<std::size_t>(site)];
    }

    /// Distinct sites named by any task, ascending, without the avoided ones.
    const std::vector<int>& namedSites() const noexcept { return namedSites_; }

    /// Warnings from compilation (e.g. `&` and `|` mixed without parentheses).
    const std::vector<std::string>& warnings() const noexcept { return warnings_; }

    /// Per task, which local atoms are forced false by global avoidance.
    std::vector<std::uint8_t> forcedFalse(int t) const;

    /// Index (0-based) of the first task that no assignment of its atoms can
    /// make true (avoided sites count as never visited), or -1 if none.
    int firstUnsatisfiableTask() const;

    /// What is left of the mission after the robot visited `visits` (site
    /// indices, in order): the current task, its residual formula and the
    /// later tasks (see MissionRest).
    MissionRest restAfter(const std::vector<int>& visits) const;

    /// The longest postfix program, for sizing evaluation stacks.
    std::size_t maxProgramSize() const noexcept { return maxProgram_; }

private:
    std::vector<Task> tasks_;
    std::vector<int> avoid_;
    std::vector<std::uint8_t> avoidMask_;
    std::vector<std::string> siteNames_;
    std::vector<std::string> warnings_;
    std::vector<int> atomIndex_;  // numTasks x numSites
    std::vector<int> namedSites_;
    std::size_t maxProgram_ = 0;
};

}  // namespace missionplan
