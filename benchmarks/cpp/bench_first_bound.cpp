// The exact solver's lower bound at the start (LowerBound.h) on problem
// files, with the seconds it took to build, for comparing bounds without a
// search: the ratio to a known optimum says how tight the bound is.
// Prints CSV, one row per file. benchmarks/exact_bound.py runs it next to
// bench_exact_bound and divides by the optimum found there.
//
//   bench_first_bound FILE...

#include <cstdio>
#include <string>
#include <vector>

#include "BenchCommon.h"
#include "problem/ProblemIO.h"
#include "solve/DetourTable.h"
#include "solve/LowerBound.h"
#include "solve/ResidualModel.h"

using namespace missionplan;

int main(int argc, char** argv) {
    std::printf("file,first_bound,bound_cpu_s\n");
    for (int i = 1; i < argc; ++i) {
        const std::string file = argv[i];
        const Problem problem = readProblemFile(file);
        const Mission& mission = problem.mission();
        const double c0 = bench::threadCpuSeconds();
        std::vector<int> moves;
        for (int s = 0; s < problem.numSites(); ++s)
            if (!mission.isAvoided(s)) moves.push_back(s);
        detail::ResidualModel model(mission);
        const detail::DetourTable detours(problem.costs(), moves);
        detail::LowerBound bound(problem.costs(), moves, detours.size() == 0, model);
        const std::uint32_t first = model.initial();
        const double h0 =
            first == detail::ResidualModel::kGoal || first == detail::ResidualModel::kDead ? 0.0 : bound(first, -1);
        const double cpu = bench::threadCpuSeconds() - c0;
        std::printf("%s,%.10g,%.6g\n", file.c_str(), h0, cpu);
    }
    return 0;
}
