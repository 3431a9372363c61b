#pragma once
// "Did you mean ...?" for unknown names: sites in a mission or in `avoid`,
// flags, settings. One rule everywhere, so every front end suggests alike.

#include <string>
#include <string_view>
#include <vector>

namespace missionplan {

/// Case-insensitive optimal-string-alignment distance (Levenshtein plus the
/// transposition of two adjacent characters, so "MIAL" is 1 from "MAIL").
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `name`, or "" when none is reasonably close:
/// a case-insensitive match first, else the smallest distance within
/// max(1, length / 3) (a transposition counts 1); ties go to the longer
/// common prefix, then to the nearer character at the first difference
/// (R3 -> R2, not R1), then to the earlier candidate. Names longer than 64
/// characters get no suggestion (the distance is quadratic).
std::string closestName(std::string_view name, const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" for the closest candidate, or "".
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace missionplan
