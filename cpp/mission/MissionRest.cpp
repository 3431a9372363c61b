#include "mission/MissionRest.h"

namespace missionplan {

std::string MissionRest::text(const std::vector<std::string>& siteNames) const {
    std::string out;
    if (done || impossible()) return out;
    auto piece = [&](const Formula& f) {
        if (f.isTrue()) return;
        if (!out.empty()) out += " ; ";
        out += f.text(siteNames);
    };
    piece(residual);
    for (const Formula& f : remaining) piece(f);
    return out;
}

}  // namespace missionplan
