if(SANDPILE_SLOW_TEST_TARGETS)
  # `sandpile submit` on a real single-node Slurm cluster that each test starts and stops
  # (skipped when the Slurm packages are missing). Slurm's ports are fixed by its config, so the
  # tests hold one resource lock and never run side by side.
  add_executable(test_slurm
    slurm_cluster.cpp
    test_submit.cpp
    ../scheduler/scheduler_test_support.cpp)
  target_include_directories(test_slurm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scheduler)
  target_link_libraries(test_slurm PRIVATE sandpile_store fmt::fmt GTest::gtest_main
    sandpile_warnings)
  target_compile_definitions(test_slurm PRIVATE
    SANDPILE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SANDPILE_BINARY="$<TARGET_FILE:sandpile>")
  add_dependencies(test_slurm sandpile)
  gtest_discover_tests(test_slurm DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "slurm" RESOURCE_LOCK slurm_cluster TIMEOUT 600)
  # The farm test needs to know whether `sandpile run --mpi` exists in this build.
  if(SANDPILE_MPI)
    target_compile_definitions(test_slurm PRIVATE SANDPILE_MPI=1)
  endif()
endif()

# The scripts `submit --dry-run` prints: no cluster needed.
sandpile_add_test(test_submit_scripts
  SOURCES
    test_submit_scripts.cpp
    ../scheduler/scheduler_test_support.cpp
  LIBS sandpile_store fmt::fmt
  LABELS sweep)
target_include_directories(test_submit_scripts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scheduler)
add_dependencies(test_submit_scripts sandpile)
