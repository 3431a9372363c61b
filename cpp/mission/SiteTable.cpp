#include "mission/SiteTable.h"

#include "common/Suggest.h"

namespace missionplan::language {

SiteTable::SiteTable(const std::vector<std::string>& names) : names_(names) {
    index_.reserve(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) index_.emplace(names[i], static_cast<int>(i));
}

int SiteTable::find(std::string_view name) const {
    auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
}

std::string SiteTable::suggest(std::string_view name) const { return closestName(name, names_); }

}  // namespace missionplan::language
