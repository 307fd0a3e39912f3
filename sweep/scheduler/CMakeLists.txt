# The scheduler of `sandpile run`: the per-run drop loop with checkpoints, the worker pool,
# leases, progress, signals, and the MPI task farm (SANDPILE_MPI).
add_library(sandpile_scheduler STATIC
  byte_fields.cpp
  lease_keeper.cpp
  mpi_farm.cpp
  mpi_messages.cpp
  owner_id.cpp
  probe_executor.cpp
  progress.cpp
  run_checkpoint.cpp
  run_executor.cpp
  run_results.cpp
  scheduler.cpp
  step_results.cpp
  stop_signal.cpp
  sweep_context.cpp
  worker_pool.cpp)
# Headers are included as "sweep/scheduler/..." from the repository root.
target_include_directories(sandpile_scheduler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_compile_features(sandpile_scheduler PUBLIC cxx_std_20)
target_link_libraries(sandpile_scheduler
  PUBLIC sandpile_engine sandpile_store Threads::Threads fmt::fmt
  PRIVATE sandpile_warnings)
if(TARGET sandpile_study)
  target_link_libraries(sandpile_scheduler PUBLIC sandpile_study)
endif()
if(SANDPILE_MPI)
  target_link_libraries(sandpile_scheduler PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sandpile_scheduler PRIVATE SANDPILE_MPI=1)
endif()
