#pragma once
// Missions and costs built by hand, shared by the C++ tests that do not go
// through the compiler (the verifier and the GA): postfix instructions, site
// names s0, s1, ... and costs on a line.
#include <cstdlib>
#include <string>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"

namespace missionplan::test_support {

/// The postfix instruction that reads a task's local atom i.
inline Instr atom(int i) { return {Op::Atom, i, 0}; }
inline const Instr AND{Op::And, 0, 0}, OR{Op::Or, 0, 0}, NOT{Op::Not, 0, 0};

/// Site names s0 .. s(n-1).
inline std::vector<std::string> names(int n) {
    std::vector<std::string> s;
    for (int i = 0; i < n; ++i) s.push_back("s" + std::to_string(i));
    return s;
}

/// Costs on a line: c(S, a) = 1 + a, c(a, b) = |a - b| + 0.5 for a != b.
inline CostMatrix lineCosts(int n) {
    std::vector<double> start(static_cast<std::size_t>(n)), c(static_cast<std::size_t>(n * n));
    for (int a = 0; a < n; ++a) {
        start[static_cast<std::size_t>(a)] = 1.0 + a;
        for (int b = 0; b < n; ++b) c[static_cast<std::size_t>(a * n + b)] = a == b ? 0.0 : std::abs(a - b) + 0.5;
    }
    return CostMatrix(start, c);
}

}  // namespace missionplan::test_support
