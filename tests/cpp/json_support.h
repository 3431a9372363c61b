#pragma once
// JSON helpers shared by the C++ tests of the problem and result formats.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace missionplan::test_support {

/// The spec's example problem (semantics.md), as JSON.
inline nlohmann::json specExample() {
    return nlohmann::json::parse(R"({
      "schema": "missionplan.problem/1",
      "sites": ["A1", "A2", "R1"],
      "start_costs": [4.0, 2.5, 7.0],
      "costs": [[0, 1.5, 3], [1.5, 0, 2], [3, 2, 0]],
      "mission": "(<>A1 | <>A2) ; <>R1",
      "avoid": []
    })");
}

/// The keys of an object, in their order.
inline std::vector<std::string> keys(const nlohmann::ordered_json& o) {
    std::vector<std::string> k;
    for (auto it = o.begin(); it != o.end(); ++it) k.push_back(it.key());
    return k;
}

}  // namespace missionplan::test_support
