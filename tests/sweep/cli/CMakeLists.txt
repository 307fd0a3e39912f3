# The command line, run as a process: what the benchmarks report, what simulate and the store
# commands write, the progress line of simulate, and every --help; and the careful user's bad
# inputs of issue 35 (outputs over inputs, failed writes, the store's own failures, the cost
# guard, numbers out of range, input limits, a runaway query).
sandpile_add_test(test_cli
  SOURCES
    test_bench_sleeping.cpp
    test_cost_guard.cpp
    test_help_text.cpp
    test_input_limits.cpp
    test_number_limits.cpp
    test_output_safety.cpp
    test_query_interrupt.cpp
    test_simulate_outputs.cpp
    test_small_refusals.cpp
    test_store_failures.cpp
    test_store_outputs.cpp
    test_terminal_output.cpp
  LIBS sandpile_cli sandpile_store nlohmann_json::nlohmann_json
  LABELS sweep)
add_dependencies(test_cli sandpile)
# README's Python snippet, run on real outputs with the standard library (.ci/packages.txt
# installs python3).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME ReadmePythonSnippet.ReadsTheCsvAndTheStoreWithoutOptions
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_python_snippet.py
                   $<TARGET_FILE:sandpile> ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR})
  set_tests_properties(ReadmePythonSnippet.ReadsTheCsvAndTheStoreWithoutOptions
                       PROPERTIES LABELS sweep)
endif()
