#include "solve/Islands.h"

#include "solve/GeneticAlgorithm.h"

namespace missionplan {

namespace {

bool fitter(const PlanIndividual& a, const PlanIndividual& b) {
    if (a.valid != b.valid) return a.valid;
    if (a.valid) return a.cost < b.cost;
    return a.tasksCompleted > b.tasksCompleted;
}

}  // namespace

std::uint64_t Islands::islandSeed(std::uint64_t seed, std::size_t i) noexcept {
    if (i == 0) return seed;
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(i) + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

Islands::Islands(const Problem& problem, const GaParams& params, std::uint64_t seed)
    : migrationInterval_(params.migrationInterval) {
    const std::size_t n = static_cast<std::size_t>(std::max(params.threads, 1));
    for (std::size_t i = 0; i < n; ++i)
        islands_.push_back(
            std::make_unique<GaPlanSearch>(problem, params, islandSeed(seed, i),
                                           i == 0 ? nullptr : islands_.front()->localSearch().sharedCandidates()));
    improved_.assign(n, 0);
    // Island 0 runs on the calling thread.
    for (std::size_t i = 1; i < n; ++i) threads_.emplace_back([this, i] { worker(i); });
}

Islands::~Islands() {
    if (threads_.empty()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = Job::Quit;
        ++round_;
    }
    start_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void Islands::doJob(std::size_t i, Job job) {
    if (job == Job::Initialise)
        islands_[i]->initialise();
    else if (job == Job::Generation)
        improved_[i] = islands_[i]->generation();
}

void Islands::worker(std::size_t i) {
    std::uint64_t seen = 0;
    for (;;) {
        Job job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            start_.wait(lock, [&] { return round_ != seen; });
            seen = round_;
            job = job_;
        }
        if (job == Job::Quit) return;
        doJob(i, job);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--pending_ == 0) done_.notify_one();
        }
    }
}

void Islands::runAll(Job job) {
    if (!threads_.empty()) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            job_ = job;
            pending_ = threads_.size();
            ++round_;
        }
        start_.notify_all();
    }
    doJob(0, job);
    if (!threads_.empty()) {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [&] { return pending_ == 0; });
    }
}

void Islands::setDeadline(Deadline::Clock::time_point start, double seconds, InterruptCheck interrupted) {
    deadlines_.clear();
    deadlines_.reserve(islands_.size());
    for (std::size_t i = 0; i < islands_.size(); ++i)
        deadlines_.emplace_back(start, seconds, i == 0 ? std::move(interrupted) : InterruptCheck{}, &shared_);
    for (std::size_t i = 0; i < islands_.size(); ++i) islands_[i]->setDeadline(&deadlines_[i]);
}

double Islands::firstValidS() const {
    double t = -1.0;
    for (const auto& island : islands_) {
        const double f = island->firstValidS();
        if (f >= 0.0 && (t < 0.0 || f < t)) t = f;
    }
    return t;
}

void Islands::updateBest() {
    for (const auto& island : islands_)
        if (fitter(island->best(), best_)) best_ = island->best();
}

void Islands::initialise() {
    runAll(Job::Initialise);
    best_ = islands_[0]->best();
    updateBest();
}

bool Islands::generation() {
    runAll(Job::Generation);
    ++generations_;
    const std::size_t n = islands_.size();
    if (n > 1 && migrationInterval_ > 0 && generations_ % migrationInterval_ == 0) {
        // Ring: island i receives island i-1's best (copied first, so the
        // order of the exchanges does not matter).
        std::vector<PlanIndividual> migrants;
        for (const auto& island : islands_) migrants.push_back(island->best());
        for (std::size_t i = 0; i < n; ++i) islands_[i]->immigrate(migrants[(i + n - 1) % n]);
    }
    const PlanIndividual before = best_;
    updateBest();
    return fitter(best_, before);
}

int Islands::validCount() const {
    int v = 0;
    for (const auto& island : islands_) v += island->validCount();
    return v;
}

std::uint64_t Islands::evaluations() const {
    std::uint64_t e = 0;
    for (const auto& island : islands_) e += island->evaluations();
    return e;
}

}  // namespace missionplan
