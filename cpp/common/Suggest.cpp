#include "common/Suggest.h"

#include <algorithm>
#include <cstdlib>
#include <tuple>

namespace missionplan {

namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

constexpr std::size_t kMaxLength = 64;

}  // namespace

int editDistance(std::string_view a, std::string_view b) {
    // Three rows: the transposition looks two rows back.
    const std::size_t m = b.size();
    std::vector<int> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= m; ++j) {
            const bool same = lower(a[i - 1]) == lower(b[j - 1]);
            int d = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
                d = std::min(d, prev2[j - 2] + 1);
            cur[j] = d;
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[m];
}

std::string closestName(std::string_view name, const std::vector<std::string>& candidates) {
    if (name.size() > kMaxLength) return "";
    for (const std::string& s : candidates)
        if (s.size() == name.size() &&
            std::equal(s.begin(), s.end(), name.begin(), [](char x, char y) { return lower(x) == lower(y); }))
            return s;
    const int limit = std::max(1, static_cast<int>(name.size()) / 3);
    // (distance, -common prefix, gap at the first difference, index): smaller is better.
    std::tuple<int, int, int, std::size_t> best{limit + 1, 0, 0, 0};
    bool found = false;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const std::string& s = candidates[k];
        if (s.size() > kMaxLength) continue;
        const int lengthGap = std::abs(static_cast<int>(s.size()) - static_cast<int>(name.size()));
        if (lengthGap > limit) continue;
        const int d = editDistance(s, name);
        if (d > limit) continue;
        std::size_t p = 0;
        while (p < s.size() && p < name.size() && lower(s[p]) == lower(name[p])) ++p;
        const int gap = (p < s.size() && p < name.size()) ? std::abs(lower(s[p]) - lower(name[p])) : 0;
        const std::tuple<int, int, int, std::size_t> key{d, -static_cast<int>(p), gap, k};
        if (key < best) best = key, found = true;
    }
    return found ? candidates[std::get<3>(best)] : "";
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
    const std::string guess = closestName(name, candidates);
    return guess.empty() ? "" : "; did you mean '" + guess + "'?";
}

}  // namespace missionplan
