find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per component; each links the core library, like the
# Python module and the CLI do.
file(GLOB MISSIONPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${MISSIONPLAN_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE missionplan_core GTest::gtest GTest::gtest_main)
  missionplan_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()

# ---------------------------------------------------------------------------
# missionplan-cli end to end: output, exit statuses (2 for every bad input),
# and a quiet stderr when it is not a terminal.
if(TARGET missionplan-cli)
  set(cli_data ${CMAKE_SOURCE_DIR}/tests/data)
  add_test(NAME cli_solve_exact
           COMMAND $<TARGET_FILE:missionplan-cli> solve ${cli_data}/cli_small.json --solver exact)
  set_tests_properties(cli_solve_exact PROPERTIES
    PASS_REGULAR_EXPRESSION "\"plan\": \\[[ \n]*\"A2\",[ \n]*\"R1\"[ \n]*\\],[ \n]*\"solver\": \"exact\",[ \n]*\"optimal\": true")

  function(missionplan_cli_test name rc args)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:missionplan-cli> "-DCLI_ARGS=${args}" -DEXPECT_RC=${rc}
                     ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  endfunction()
  missionplan_cli_test(cli_solve_exact_quiet 0 "solve|${cli_data}/cli_small.json|--solver|exact|--json"
    "-DEXPECT_STDOUT=\"cost\": 4.5,.*\"tasks_completed\": 2" -DEXPECT_NO_STDERR=ON)
  missionplan_cli_test(cli_solve_ga_seeded 0 "solve|${cli_data}/cli_small.json|--seed|3|--generations|30"
    "-DEXPECT_STDOUT=\"valid\": true.*\"seed\": 3.*\"generations\": 30" -DEXPECT_NO_STDERR=ON)
  missionplan_cli_test(cli_solve_ucs 0 "solve|${cli_data}/cli_small.json|--solver|ucs|--max-states|1000"
    "-DEXPECT_STDOUT=\"cost\": 4.5")
  missionplan_cli_test(cli_verify 0 "verify|${cli_data}/cli_small.json|A1|A2|R1|A1"
    "-DEXPECT_STDOUT=\"valid\": true,[ \n]*\"cost\": 7.5,.*\"completion\": \\[[ \n]*1,[ \n]*3[ \n]*\\]")
  missionplan_cli_test(cli_version 0 "--version" "-DEXPECT_STDOUT=^missionplan-cli [0-9]")
  missionplan_cli_test(cli_warning 0 "solve|${cli_data}/cli_warning.json|--solver|exact"
    "-DEXPECT_STDERR=^missionplan-cli: warning: mission: column " "-DEXPECT_STDOUT=\"valid\": true")
  # A misspelt flag or command: exit 2 and the name it meant (common/Suggest.h;
  # "." stands for the ";" a CMake list cannot hold).
  missionplan_cli_test(cli_flag_suggestion 2 "solve|${cli_data}/cli_small.json|--time-limt|3"
    "-DEXPECT_STDERR=^missionplan-cli: error: unknown option '--time-limt'. did you mean '--time-limit'\\?")
  missionplan_cli_test(cli_flag_suggestion_equals 2 "solve|${cli_data}/cli_small.json|--sed=3"
    "-DEXPECT_STDERR=unknown option '--sed'. did you mean '--seed'\\?")
  missionplan_cli_test(cli_command_suggestion 2 "slove|${cli_data}/cli_small.json"
    "-DEXPECT_STDERR=^missionplan-cli: error: unknown command 'slove'. did you mean 'solve'\\?")
  missionplan_cli_test(cli_bad_cost 2 "solve|${cli_data}/cli_bad_cost.json"
    "-DEXPECT_STDERR=^missionplan-cli: error: [^\n]*cli_bad_cost.json: costs\\[2\\]\\[1\\]: cost must be >= 0")
  missionplan_cli_test(cli_syntax_error 2 "solve|${cli_data}/io_syntax_error.json"
    "-DEXPECT_STDERR=io_syntax_error.json: line 4, column 3: ")
  missionplan_cli_test(cli_missing_file 2 "solve|${cli_data}/no_such_file.json"
    "-DEXPECT_STDERR=no_such_file.json: cannot open file")
  missionplan_cli_test(cli_unsatisfiable 2 "solve|${cli_data}/cli_unsatisfiable.json"
    "-DEXPECT_STDERR=mission: column 8: task 2 \\(<>A1 & !<>A1\\) is unsatisfiable")
  # Messages that teach (issue 14): at the avoided site's column; LTL spellings; a scenario given to solve.
  missionplan_cli_test(cli_avoided_site 2 "solve|${cli_data}/cli_avoided_site.json"
    "-DEXPECT_STDERR=mission: column 8: task 2 \\(WET\\) is unsatisfiable: [^\n]*it names the avoided site WET")
  missionplan_cli_test(cli_temporal_spellings 0 "solve|${cli_data}/cli_temporal.json|--solver|exact|--json"
    "-DEXPECT_STDOUT=\"plan\": \\[[ \n]*\"MAIL\",[ \n]*\"KITCHEN\"[ \n]*\\]")
  missionplan_cli_test(cli_until 2 "solve|${cli_data}/cli_until.json"
    "-DEXPECT_STDERR=mission: column 10: 'U' \\(until\\) is not part of the mission language; to reach MAIL without visiting KITCHEN on the way, write the task 'MAIL & !KITCHEN'")
  missionplan_cli_test(cli_scenario_to_solve 2 "solve|${CMAKE_SOURCE_DIR}/examples/depot.mission"
    "-DEXPECT_STDERR=depot.mission: this is a scenario file [^\n]*plan it with 'missionplan plan [^']*depot.mission'")
  missionplan_cli_test(cli_bad_solver 2 "solve|${cli_data}/cli_small.json|--solver|foo" "-DEXPECT_STDERR=--solver")
  missionplan_cli_test(cli_bad_seed 2 "solve|${cli_data}/cli_small.json|--seed|-1" "-DEXPECT_STDERR=--seed")
  missionplan_cli_test(cli_bad_time_limit 2 "solve|${cli_data}/cli_small.json|--time-limit|0"
    "-DEXPECT_STDERR=--time-limit")
  missionplan_cli_test(cli_unknown_flag 2 "solve|${cli_data}/cli_small.json|--bogus" "-DEXPECT_STDERR=--bogus")
  missionplan_cli_test(cli_no_subcommand 2 "" "-DEXPECT_STDERR=subcommand")
  missionplan_cli_test(cli_verify_unknown_site 2 "verify|${cli_data}/cli_small.json|A1|Nowhere"
    "-DEXPECT_STDERR=unknown site 'Nowhere'")
  missionplan_cli_test(cli_seed_too_large 2 "solve|${cli_data}/cli_small.json|--seed|36893488147419103232"
    "-DEXPECT_STDERR=--seed: must be an integer between 0 and 18446744073709551615")
  missionplan_cli_test(cli_time_limit_inf 2 "solve|${cli_data}/cli_small.json|--time-limit|inf"
    "-DEXPECT_STDERR=--time-limit: must be a finite number")
  missionplan_cli_test(cli_population_too_large 2 "solve|${cli_data}/cli_small.json|--population|1000000000"
    "-DEXPECT_STDERR=--population: must be at most 100000")
  # The core names the option by its keyword (threads); the CLI by its flag.
  missionplan_cli_test(cli_threads_too_many 2 "solve|${cli_data}/cli_small.json|--threads|2000"
    "-DEXPECT_STDERR=--threads: must be between 1 and 1024")
  missionplan_cli_test(cli_genome_cells 2 "solve|${cli_data}/cli_small.json|--population|100000|--genome-length|1000"
    "-DEXPECT_STDERR=--genome-length: population x genome length x threads is")
  if(EXISTS /dev/full)
    # Lost output is an error (exit 2), not success.
    add_test(NAME cli_stdout_full
             COMMAND sh -c "\"$1\" solve \"$2\" > /dev/full 2>&1; echo \"exit status $?\"" sh
                     $<TARGET_FILE:missionplan-cli> ${cli_data}/cli_small.json)
    set_tests_properties(cli_stdout_full PROPERTIES
      PASS_REGULAR_EXPRESSION "^exit status 2")
  endif()
  missionplan_cli_test(cli_verify_did_you_mean 2 "verify|${cli_data}/cli_small.json|A1|a2"
    "-DEXPECT_STDERR=unknown site 'a2' [^\n]*; did you mean 'A2'\\?")
endif()
