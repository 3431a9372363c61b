// GA wall time in a preset's configuration (by default "paper": population
// 150, 100 generations) on random Euclidean problems. Prints CSV, one row per
// run.
//
//   bench_ga [--sizes 10,20,30,50,70,100] [--shapes tsp,and_of_ors,errands]
//            [--seeds 5] [--preset paper] [--repeats 3] [--seed 1]
//
// Problem `p` (0-based) of a shape and size is drawn from Rng(seed + p + 7919 n);
// the GA runs with seed p + 1. The timing wraps missionplan::solve(), the call
// both command lines and Python make (including the satisfiability check).
// Each run is repeated `repeats` times (same seed, so the same plan: the runs
// are deterministic). wall_s is the fastest wall time, wall_max_s the slowest;
// cpu_s is the least CPU time of the thread (what the run takes on a core of
// its own, without the time other processes on a shared machine take).

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "BenchCommon.h"
#include "solve/Solve.h"

using namespace missionplan;

int main(int argc, char** argv) {
    bench::Args args(argc, argv, {"sizes", "shapes", "seeds", "preset", "repeats", "seed"});
    const auto sizes = args.ints("sizes", "10,20,30,50,70,100");
    const auto shapes = args.words("shapes", "tsp,and_of_ors,errands");
    const int seeds = static_cast<int>(args.num("seeds", 5));
    const std::string preset = args.get("preset", "paper");
    const auto seed = static_cast<std::uint64_t>(args.num("seed", 1));
    const int repeats = std::max(1, static_cast<int>(args.num("repeats", 3)));

    std::cout
        << "shape,sites,tasks,genome,seed,preset,cpu_s,wall_s,wall_max_s,solver_time_s,generations,evaluations,valid,"
           "tasks_completed,cost\n";
    for (const std::string& shape : shapes) {
        for (int n : sizes) {
            for (int p = 0; p < seeds; ++p) {
                Rng rng(seed + static_cast<std::uint64_t>(p) + 7919u * static_cast<std::uint64_t>(n));
                const std::string text = bench::missionOfShape(shape, n, rng);
                const Problem problem = bench::euclideanProblem(n, text, rng);
                SolveOptions opt;
                opt.solver = "ga";
                opt.preset = preset;
                opt.seed = static_cast<std::uint64_t>(p) + 1;
                Result r;
                double cpu = 1e300, wall = 1e300, wallMax = 0.0, solverTime = 1e300;
                for (int rep = 0; rep < repeats; ++rep) {
                    const double c0 = bench::threadCpuSeconds();
                    const auto t0 = bench::Clock::now();
                    r = solve(problem, opt);
                    const double w = bench::secondsSince(t0);
                    cpu = std::min(cpu, bench::threadCpuSeconds() - c0);
                    wall = std::min(wall, w);
                    wallMax = std::max(wallMax, w);
                    solverTime = std::min(solverTime, r.timeS);
                }
                std::printf("%s,%d,%d,%zu,%llu,%s,%.6f,%.6f,%.6f,%.6f,%d,%llu,%d,%d,%.4f\n", shape.c_str(), n,
                            problem.mission().numTasks(), problem.mission().namedSites().size(),
                            static_cast<unsigned long long>(opt.seed), preset.c_str(), cpu, wall, wallMax, solverTime,
                            r.generations, static_cast<unsigned long long>(r.evaluations), r.valid ? 1 : 0,
                            r.tasksCompleted, r.valid ? r.cost : -1.0);
                std::fflush(stdout);
            }
        }
    }
    return 0;
}
