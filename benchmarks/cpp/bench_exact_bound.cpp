// `exact` with its lower bound off (plain Dijkstra) and on (A*), on problem
// files: states stored, states expanded and seconds. Prints CSV, one row per
// (file, mode). benchmarks/exact_bound.py writes the problems and runs it.
//
//   bench_exact_bound [--modes off,on] [--time-limit 60] [--max-states 20000000] FILE...
//
// Modes: `off` (ExactParams::heuristic = false), `on` (the default). The
// search is deterministic, so one run per mode; wall_s is the solver's own
// clock (the bound's set-up included), cpu_s the thread's CPU time.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "BenchCommon.h"
#include "problem/ProblemIO.h"
#include "solve/ExactSolver.h"

using namespace missionplan;

int main(int argc, char** argv) {
    std::vector<std::string> files, rest;
    rest.push_back(argv[0]);
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) == 0 && i + 1 < argc) {
            rest.push_back(a);
            rest.push_back(argv[++i]);
        } else {
            files.push_back(a);
        }
    }
    std::vector<char*> ptrs;
    for (std::string& s : rest) ptrs.push_back(s.data());
    bench::Args args(static_cast<int>(ptrs.size()), ptrs.data(), {"modes", "time-limit", "max-states"});
    const auto modes = args.words("modes", "off,on");
    const double timeLimit = args.num("time-limit", 60.0);
    const auto maxStates = static_cast<std::uint64_t>(args.num("max-states", 20'000'000));

    std::cout << "file,mode,status,cpu_s,wall_s,states,expanded,cost,stop_reason\n";
    for (const std::string& file : files) {
        const Problem problem = readProblemFile(file);
        for (const std::string& mode : modes) {
            ExactParams params;
            params.heuristic = mode == "on";
            params.timeLimit = timeLimit;
            params.maxStates = maxStates;
            const double c0 = bench::threadCpuSeconds();
            const Result r = ExactSolver(problem, params).solve();
            const double cpu = bench::threadCpuSeconds() - c0;
            std::printf("%s,%s,%s,%.6g,%.6g,%llu,%llu,%.10g,%s\n", file.c_str(), mode.c_str(),
                        r.optimal ? "optimal" : (r.provedInfeasible ? "infeasible" : "gave_up"), cpu, r.timeS,
                        static_cast<unsigned long long>(r.states), static_cast<unsigned long long>(r.evaluations),
                        r.valid ? r.cost : -1.0, r.stopReason.c_str());
            std::fflush(stdout);
        }
    }
    return 0;
}
