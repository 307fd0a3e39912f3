# The scheduler's tests: real `sandpile run` processes on real files, killed and resumed.
sandpile_add_test(test_scheduler
  SOURCES
    scheduler_test_support.cpp
    test_run_checkpoint.cpp
    test_run_executor.cpp
    test_probe_executor.cpp
    test_sweep_process.cpp
    test_kill_resume.cpp
    test_stop_inside_a_drop.cpp
    test_shard_mpi.cpp
    test_store_safety.cpp
    test_read_only_store.cpp
    test_progress.cpp
  LIBS sandpile_scheduler sandpile_store
  LABELS sweep)
# The MPI test needs to know whether `sandpile run --mpi` exists in this build.
if(SANDPILE_MPI)
  target_compile_definitions(test_scheduler PRIVATE SANDPILE_MPI=1)
endif()
