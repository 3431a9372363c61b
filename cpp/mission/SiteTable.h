#pragma once
// Site names of a problem, looked up by the mission compiler, with "did you
// mean" suggestions for unknown names. Internal to the compiler.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace missionplan::language {

class SiteTable {
public:
    /// Keeps a reference to `names`, which must outlive the table. When a
    /// name occurs twice the first index wins.
    explicit SiteTable(const std::vector<std::string>& names);

    int size() const noexcept { return static_cast<int>(names_.size()); }
    /// Site index of `name` (case sensitive), or -1.
    int find(std::string_view name) const;
    /// The known name closest to `name`, or "" when none is reasonably close
    /// (closestName in common/Suggest.h: case, transpositions, edit distance).
    std::string suggest(std::string_view name) const;

private:
    const std::vector<std::string>& names_;
    std::unordered_map<std::string_view, int> index_;
};

}  // namespace missionplan::language
