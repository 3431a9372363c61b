#include "geometry/MixtureValidStateSampler.h"

#include <algorithm>

#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>

namespace missionplan::geometry {

namespace ob = ompl::base;

MixtureValidStateSampler::MixtureValidStateSampler(const ob::SpaceInformation* si, const RoadmapParams& params,
                                                   double defaultStdDev)
    : ob::ValidStateSampler(si) {
    name_ = "mixture";
    const double stddev = params.samplerStdDev > 0.0 ? params.samplerStdDev : defaultStdDev;
    const unsigned attempts = static_cast<unsigned>(params.samplerAttempts);
    auto bridge = std::make_shared<ob::BridgeTestValidStateSampler>(si);
    bridge->setStdDev(stddev);
    bridge->setNrAttempts(attempts);
    auto gaussian = std::make_shared<ob::GaussianValidStateSampler>(si);
    gaussian->setStdDev(stddev);
    gaussian->setNrAttempts(attempts);
    auto obstacle = std::make_shared<ob::ObstacleBasedValidStateSampler>(si);
    obstacle->setNrAttempts(attempts);
    auto uniform = std::make_shared<ob::UniformValidStateSampler>(si);
    // The uniform sampler is also the fallback: give it more tries so that a
    // cluttered map still yields milestones.
    uniform->setNrAttempts(std::max(100u, attempts));
    samplers_ = {bridge, gaussian, obstacle, uniform};
    const double w[4] = {params.bridgeWeight, params.gaussianWeight, params.obstacleWeight, params.uniformWeight};
    double sum = 0.0;
    for (double x : w) {
        sum += x;
        cumulative_.push_back(sum);
    }
    drawn_.assign(4, 0);
}

bool MixtureValidStateSampler::sample(ob::State* state) {
    const double r = rng_.uniform01() * cumulative_.back();
    std::size_t k = 0;
    while (k + 1 < cumulative_.size() && (r >= cumulative_[k] || cumulative_[k] == (k ? cumulative_[k - 1] : 0.0))) ++k;
    ++drawn_[k];
    if (samplers_[k]->sample(state)) return true;
    if (k == 3) return false;
    ++fallbacks_;
    return samplers_[3]->sample(state);
}

bool MixtureValidStateSampler::sampleNear(ob::State* state, const ob::State* near, double distance) {
    return samplers_[3]->sampleNear(state, near, distance);
}

}  // namespace missionplan::geometry
