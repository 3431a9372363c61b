# C++ benchmark programs: each links the core library and prints CSV on
# stdout. benchmarks/run_core_benchmarks.py builds them (Release, build/bench),
# runs them on one core and writes benchmarks/out/. Not tests: nothing here
# passes or fails on timing.
foreach(name bench_verifier bench_ga bench_exact bench_exact_bound bench_first_bound)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE missionplan_core)
  missionplan_warnings(${name})
endforeach()
