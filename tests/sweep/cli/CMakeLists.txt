# The command line, run as a process: what the benchmarks report.
sandpile_add_test(test_cli
  SOURCES
    test_bench_sleeping.cpp)
add_dependencies(test_cli sandpile)
