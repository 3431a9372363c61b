#pragma once
// A matrix-level mission problem: sites, travel costs and a compiled mission.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"

namespace missionplan {

/// InputError("sites", "too many sites (...)") when n is over limits::kMaxSites
/// (readers call it before any n x n work; Problem's constructors do too).
void checkSiteCount(std::size_t n);

class Problem {
public:
    /// Validates everything and compiles the mission. Throws InputError naming
    /// the field and the reason: "sites[3]" (bad or duplicate name),
    /// "start_costs" (wrong length), "costs[2][1]" (negative, non-finite, a
    /// non-zero diagonal), "avoid[0]" (unknown site), "mission" (syntax error
    /// with column, unknown site with a suggestion).
    Problem(std::vector<std::string> sites, std::vector<double> startCosts, std::vector<std::vector<double>> costs,
            std::string mission, std::vector<std::string> avoid = {});

    /// Euclidean costs from coordinates ("start": [x, y], "coordinates").
    static Problem fromCoordinates(std::vector<std::string> sites, std::array<double, 2> start,
                                   std::vector<std::array<double, 2>> coordinates, std::string mission,
                                   std::vector<std::string> avoid = {});

    int numSites() const noexcept { return static_cast<int>(sites_.size()); }
    const std::vector<std::string>& sites() const noexcept { return sites_; }
    const CostMatrix& costs() const noexcept { return costs_; }
    const Mission& mission() const noexcept { return mission_; }
    const std::string& missionText() const noexcept { return missionText_; }
    const std::vector<std::string>& avoidNames() const noexcept { return avoidNames_; }
    /// Index of a site by name, or -1.
    int siteIndex(const std::string& name) const;

    /// Coordinates when the problem was given by them (kept for writing back).
    const std::optional<std::array<double, 2>>& start() const noexcept { return start_; }
    const std::vector<std::array<double, 2>>& coordinates() const noexcept { return coordinates_; }

    /// Names of plan sites.
    std::vector<std::string> names(const std::vector<int>& plan) const;

private:
    Problem() = default;
    void init(std::vector<std::string> sites, std::vector<double> startCosts, std::vector<double> flatCosts,
              std::string mission, std::vector<std::string> avoid);

    std::vector<std::string> sites_;
    CostMatrix costs_;
    Mission mission_;
    std::string missionText_;
    std::vector<std::string> avoidNames_;
    std::optional<std::array<double, 2>> start_;
    std::vector<std::array<double, 2>> coordinates_;
};

}  // namespace missionplan
