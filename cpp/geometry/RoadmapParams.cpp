#include "geometry/RoadmapParams.h"

#include <cmath>
#include <string>

#include "common/Error.h"
#include "common/Limits.h"

namespace missionplan::geometry {

void RoadmapParams::validate() const {
    const std::string maxMilestones = std::to_string(limits::kMaxMilestones);
    if (milestones < 1) throw InputError("milestones", "must be at least 1");
    if (milestones > limits::kMaxMilestones)
        throw InputError("milestones",
                         "must be at most " + maxMilestones + " (got " + std::to_string(milestones) + ")");
    if (kNeighbors < 1) throw InputError("k_neighbors", "must be at least 1");
    if (kNeighbors > limits::kMaxNeighbors)
        throw InputError("k_neighbors", "must be at most " + std::to_string(limits::kMaxNeighbors) + " (got " +
                                            std::to_string(kNeighbors) + ")");
    const double w[4] = {uniformWeight, bridgeWeight, gaussianWeight, obstacleWeight};
    const char* names[4] = {"uniform_weight", "bridge_weight", "gaussian_weight", "obstacle_weight"};
    for (int i = 0; i < 4; ++i)
        if (!(w[i] >= 0.0) || !std::isfinite(w[i])) throw InputError(names[i], "must be finite and >= 0");
    if (w[0] + w[1] + w[2] + w[3] <= 0.0) throw InputError("uniform_weight", "the sampler weights are all zero");
    if (!(samplerStdDev >= 0.0) || !std::isfinite(samplerStdDev))
        throw InputError("sampler_stddev", "must be finite and >= 0");
    if (samplerAttempts < 1) throw InputError("sampler_attempts", "must be at least 1");
    if (expansionMilestones < 0) throw InputError("expansion_milestones", "must be >= 0");
    if (expansionMilestones > limits::kMaxMilestones)
        throw InputError("expansion_milestones",
                         "must be at most " + maxMilestones + " (got " + std::to_string(expansionMilestones) + ")");
    if (expansionStep < 1) throw InputError("expansion_step", "must be at least 1");
    if (bridgeAttempts < 0) throw InputError("bridge_attempts", "must be >= 0");
}

}  // namespace missionplan::geometry
