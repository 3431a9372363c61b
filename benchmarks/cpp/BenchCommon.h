#pragma once
// Shared by the benchmark programs: seeded random problems (Euclidean sites,
// missions of several shapes), a wall clock and a small argument reader.
// Every random choice goes through missionplan::Rng, so a seed names a problem.

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "problem/Problem.h"
#include "solve/Rng.h"

namespace bench {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// CPU time of the calling thread, in seconds. The solvers are single-threaded,
/// so this is the wall time the work would take on a core of its own: unlike
/// the wall clock, it does not count time other processes on a shared machine
/// take from this core.
inline double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// `--name value` pairs; unknown names are an error so typos do not go unseen.
class Args {
public:
    Args(int argc, char** argv, std::vector<std::string> known) {
        for (int i = 1; i < argc; ++i) {
            std::string a = argv[i];
            bool ok = false;
            for (const auto& k : known) ok = ok || a == "--" + k;
            if (!ok || i + 1 >= argc) {
                std::cerr << "usage: " << argv[0];
                for (const auto& k : known) std::cerr << " [--" << k << " V]";
                std::cerr << "\n";
                std::exit(2);
            }
            names_.push_back(a.substr(2));
            values_.push_back(argv[++i]);
        }
    }
    std::string get(const std::string& name, const std::string& def) const {
        for (std::size_t i = 0; i < names_.size(); ++i)
            if (names_[i] == name) return values_[i];
        return def;
    }
    double num(const std::string& name, double def) const {
        const std::string v = get(name, "");
        return v.empty() ? def : std::stod(v);
    }
    std::vector<int> ints(const std::string& name, const std::string& def) const {
        std::vector<int> out;
        std::stringstream s(get(name, def));
        std::string item;
        while (std::getline(s, item, ',')) out.push_back(std::stoi(item));
        return out;
    }
    std::vector<std::string> words(const std::string& name, const std::string& def) const {
        std::vector<std::string> out;
        std::stringstream s(get(name, def));
        std::string item;
        while (std::getline(s, item, ',')) out.push_back(item);
        return out;
    }

private:
    std::vector<std::string> names_, values_;
};

inline std::vector<std::string> siteNames(int n) {
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back("s" + std::to_string(i));
    return names;
}

/// One big conjunction of all n sites: the mission is a TSP.
inline std::string tspMission(int n) {
    std::string m;
    for (int i = 0; i < n; ++i) m += (i ? " & s" : "s") + std::to_string(i);
    return m;
}

/// One task: an AND of ORs of 2 to 3 sites over a shuffle of all n sites
/// (a lone site when one is left over), e.g. (s3 | s7) & (s1 | s0 | s9) & ...
inline std::string andOfOrsMission(int n, missionplan::Rng& rng) {
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    rng.shuffle(order);
    std::string m;
    std::size_t i = 0;
    while (i < order.size()) {
        std::size_t left = order.size() - i;
        std::size_t g = left <= 3 ? left : 2 + rng.below(2);
        if (left - g == 1) g = left >= 4 ? 2 : left;  // no lone site at the end
        if (!m.empty()) m += " & ";
        std::string clause;
        for (std::size_t j = 0; j < g; ++j) clause += (j ? " | s" : "s") + std::to_string(order[i + j]);
        m += g > 1 ? "(" + clause + ")" : clause;
        i += g;
    }
    return m;
}

/// One errand task over the given sites (1 to 3 of them), its operator drawn
/// at random: a; a & b; a | b; a & !b; (a | b) & c; a & b & c; a | b | c;
/// atleast(2, a, b, c).
inline std::string errandTask(const std::vector<int>& s, missionplan::Rng& rng) {
    auto n = [&](std::size_t i) { return "s" + std::to_string(s[i]); };
    switch (s.size()) {
        case 1:
            return n(0);
        case 2: {
            switch (rng.below(3)) {
                case 0:
                    return n(0) + " & " + n(1);
                case 1:
                    return n(0) + " | " + n(1);
                default:
                    return n(0) + " & !" + n(1);
            }
        }
        default: {
            switch (rng.below(4)) {
                case 0:
                    return "(" + n(0) + " | " + n(1) + ") & " + n(2);
                case 1:
                    return n(0) + " & " + n(1) + " & " + n(2);
                case 2:
                    return n(0) + " | " + n(1) + " | " + n(2);
                default:
                    return "atleast(2, " + n(0) + ", " + n(1) + ", " + n(2) + ")";
            }
        }
    }
}

/// Multi-task errands naming every one of the n sites exactly once: a shuffle
/// of the sites cut into tasks of 1 to 3 sites, separated by `;`.
inline std::string errandMission(int n, missionplan::Rng& rng) {
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    rng.shuffle(order);
    std::string m;
    std::size_t i = 0;
    while (i < order.size()) {
        std::size_t g = std::min<std::size_t>(1 + rng.below(3), order.size() - i);
        std::vector<int> s(order.begin() + static_cast<long>(i), order.begin() + static_cast<long>(i + g));
        m += (m.empty() ? "" : "; ") + errandTask(s, rng);
        i += g;
    }
    return m;
}

/// `tasks` errand tasks of 1 to 3 distinct sites each, drawn from n sites
/// (sites may recur across tasks), separated by `;`.
inline std::string randomErrands(int n, int tasks, missionplan::Rng& rng) {
    std::string m;
    for (int t = 0; t < tasks; ++t) {
        std::vector<int> all(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
        rng.shuffle(all);
        all.resize(std::min<std::size_t>(1 + rng.below(3), all.size()));
        m += (t ? "; " : "") + errandTask(all, rng);
    }
    return m;
}

/// The mission of the named shape over n sites: "tsp", "and_of_ors", "errands".
inline std::string missionOfShape(const std::string& shape, int n, missionplan::Rng& rng) {
    if (shape == "tsp") return tspMission(n);
    if (shape == "and_of_ors") return andOfOrsMission(n, rng);
    if (shape == "errands") return errandMission(n, rng);
    std::cerr << "unknown mission shape '" << shape << "' (tsp, and_of_ors, errands)\n";
    std::exit(2);
}

/// n sites uniform in [0, 100]^2, the start uniform too, Euclidean costs.
inline missionplan::Problem euclideanProblem(int n, const std::string& mission, missionplan::Rng& rng) {
    std::vector<std::array<double, 2>> xy(static_cast<std::size_t>(n));
    for (auto& p : xy) p = {100.0 * rng.uniform(), 100.0 * rng.uniform()};
    std::array<double, 2> start = {100.0 * rng.uniform(), 100.0 * rng.uniform()};
    return missionplan::Problem::fromCoordinates(siteNames(n), start, std::move(xy), mission);
}

/// CSV field: quoted when it holds a comma or a quote.
inline std::string csv(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace bench
