#pragma once
// The paper's hybrid sampling: each sample comes from one of the bridge-test,
// Gaussian, obstacle-based and uniform valid-state samplers, chosen at random
// with the configured weights. A sampler that fails (the bridge test does in
// open space) is replaced by the uniform one for that sample.
// Plugged in with si->setValidStateSamplerAllocator.

#include <vector>

#include <ompl/base/ValidStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include "geometry/RoadmapParams.h"

namespace missionplan::geometry {

class MixtureValidStateSampler : public ompl::base::ValidStateSampler {
public:
    /// Weights, standard deviation and attempts from `params`; a standard
    /// deviation of 0 there means `defaultStdDev`.
    MixtureValidStateSampler(const ompl::base::SpaceInformation* si, const RoadmapParams& params, double defaultStdDev);

    bool sample(ompl::base::State* state) override;
    bool sampleNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;

    /// Samples drawn per component (bridge, Gaussian, obstacle-based, uniform)
    /// and how many of them fell back to uniform.
    const std::vector<unsigned long>& drawn() const noexcept { return drawn_; }
    unsigned long fallbacks() const noexcept { return fallbacks_; }

private:
    std::vector<ompl::base::ValidStateSamplerPtr> samplers_;  // bridge, gaussian, obstacle, uniform
    std::vector<double> cumulative_;
    std::vector<unsigned long> drawn_;
    unsigned long fallbacks_ = 0;
    ompl::RNG rng_;
};

}  // namespace missionplan::geometry
