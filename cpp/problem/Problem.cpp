#include "problem/Problem.h"

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "common/Error.h"
#include "common/Limits.h"
#include "common/Suggest.h"
#include "mission/Compiler.h"

namespace missionplan {

namespace {

bool validName(const std::string& s) {
    if (s.empty()) return false;
    auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
    if (!alpha(s[0])) return false;
    for (char c : s)
        if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
    return true;
}

// Plan costs are sums of up to millions of legs; capping each cost keeps every
// sum finite and exact enough to compare (a plan "cost" of inf would be
// neither valid nor invalid).
constexpr double kMaxCost = 1e15;

std::string number(double c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", c);
    return buf;
}

void checkCost(double c, const std::string& field) {
    if (!std::isfinite(c)) throw InputError(field, "cost must be finite");
    if (c < 0) throw InputError(field, "cost must be >= 0 (got " + number(c) + ")");
    if (c > kMaxCost)
        throw InputError(field,
                         "cost must be at most 1e15 (got " + number(c) + "); to forbid a site, list it in avoid");
}

}  // namespace

// Before any n x n allocation.
void checkSiteCount(std::size_t n) {
    if (n > limits::kMaxSites)
        throw InputError("sites", "too many sites (" + std::to_string(n) + "; the limit is " +
                                      std::to_string(limits::kMaxSites) + ")");
}

Problem::Problem(std::vector<std::string> sites, std::vector<double> startCosts, std::vector<std::vector<double>> costs,
                 std::string mission, std::vector<std::string> avoid) {
    const std::size_t n = sites.size();
    checkSiteCount(n);
    if (startCosts.size() != n)
        throw InputError("start_costs", "expected " + std::to_string(n) + " entries (one per site), got " +
                                            std::to_string(startCosts.size()));
    if (costs.size() != n)
        throw InputError("costs",
                         "expected " + std::to_string(n) + " rows (one per site), got " + std::to_string(costs.size()));
    std::vector<double> flat;
    flat.reserve(n * n);
    for (std::size_t i = 0; i < n; ++i) {
        if (costs[i].size() != n)
            throw InputError("costs[" + std::to_string(i) + "]",
                             "expected " + std::to_string(n) + " entries, got " + std::to_string(costs[i].size()));
        flat.insert(flat.end(), costs[i].begin(), costs[i].end());
    }
    init(std::move(sites), std::move(startCosts), std::move(flat), std::move(mission), std::move(avoid));
}

Problem Problem::fromCoordinates(std::vector<std::string> sites, std::array<double, 2> start,
                                 std::vector<std::array<double, 2>> coordinates, std::string mission,
                                 std::vector<std::string> avoid) {
    const std::size_t n = sites.size();
    checkSiteCount(n);
    if (coordinates.size() != n)
        throw InputError("coordinates", "expected " + std::to_string(n) + " points (one per site), got " +
                                            std::to_string(coordinates.size()));
    for (int k = 0; k < 2; ++k)
        if (!std::isfinite(start[static_cast<std::size_t>(k)])) throw InputError("start", "coordinates must be finite");
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 2; ++k)
            if (!std::isfinite(coordinates[i][static_cast<std::size_t>(k)]))
                throw InputError("coordinates[" + std::to_string(i) + "]", "coordinates must be finite");
    for (std::size_t i = 0; i <= n; ++i) {
        const auto& p = i < n ? coordinates[i] : start;
        if (std::abs(p[0]) > 1e14 || std::abs(p[1]) > 1e14)
            throw InputError(i < n ? "coordinates[" + std::to_string(i) + "]" : "start",
                             "coordinates must be within +-1e14");
    }
    auto dist = [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
        return std::hypot(a[0] - b[0], a[1] - b[1]);
    };
    std::vector<double> startCosts(n), flat(n * n);
    for (std::size_t i = 0; i < n; ++i) {
        startCosts[i] = dist(start, coordinates[i]);
        for (std::size_t j = 0; j < n; ++j) flat[i * n + j] = i == j ? 0.0 : dist(coordinates[i], coordinates[j]);
    }
    Problem p;
    p.start_ = start;
    p.coordinates_ = coordinates;
    p.init(std::move(sites), std::move(startCosts), std::move(flat), std::move(mission), std::move(avoid));
    return p;
}

void Problem::init(std::vector<std::string> sites, std::vector<double> startCosts, std::vector<double> flatCosts,
                   std::string mission, std::vector<std::string> avoid) {
    const std::size_t n = sites.size();
    if (n == 0) throw InputError("sites", "at least one site is needed");
    std::unordered_map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < n; ++i) {
        const std::string field = "sites[" + std::to_string(i) + "]";
        if (!validName(sites[i]))
            throw InputError(
                field,
                "'" + sites[i] + "' is not a valid site name (letters, digits and _, not starting with a digit)");
        auto [it, inserted] = seen.emplace(sites[i], i);
        if (!inserted)
            throw InputError(field,
                             "duplicate site name '" + sites[i] + "' (also sites[" + std::to_string(it->second) + "])");
    }
    for (std::size_t i = 0; i < n; ++i) checkCost(startCosts[i], "start_costs[" + std::to_string(i) + "]");
    // The field's name only for a bad cost: building it for each of the n^2
    // entries took most of the load time of a 2,000-site problem.
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            const double c = flatCosts[i * n + j];
            if (std::isfinite(c) && c >= 0 && c <= kMaxCost && (i != j || c == 0.0)) continue;
            const std::string field = "costs[" + std::to_string(i) + "][" + std::to_string(j) + "]";
            checkCost(c, field);
            throw InputError(field, "c(a, a) must be 0");
        }
    std::vector<int> avoidIdx;
    for (std::size_t i = 0; i < avoid.size(); ++i) {
        auto it = seen.find(avoid[i]);
        if (it == seen.end())
            throw InputError("avoid[" + std::to_string(i) + "]",
                             "unknown site '" + avoid[i] + "'" + didYouMean(avoid[i], sites));
        avoidIdx.push_back(static_cast<int>(it->second));
    }
    mission_ = compileMission(mission, sites, avoidIdx);
    sites_ = std::move(sites);
    costs_ = CostMatrix(std::move(startCosts), std::move(flatCosts));
    missionText_ = std::move(mission);
    avoidNames_ = std::move(avoid);
}

int Problem::siteIndex(const std::string& name) const {
    for (std::size_t i = 0; i < sites_.size(); ++i)
        if (sites_[i] == name) return static_cast<int>(i);
    return -1;
}

std::vector<std::string> Problem::names(const std::vector<int>& plan) const {
    std::vector<std::string> out;
    out.reserve(plan.size());
    for (int s : plan) out.push_back(sites_.at(static_cast<std::size_t>(s)));
    return out;
}

}  // namespace missionplan
