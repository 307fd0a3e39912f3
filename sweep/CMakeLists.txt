# The sweep (study files, scheduler, result store) and the `sandpile` command line.
foreach(part store study scheduler)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

add_library(sandpile_cli STATIC
  cli/trajectory_writer.cpp
  cli/simulate_command.cpp
  cli/simulate_outputs.cpp
  cli/drop_progress_line.cpp
  cli/output_path.cpp
  cli/output_file.cpp
  cli/output_guard.cpp
  cli/finish_command.cpp
  cli/summary_json.cpp
  cli/bench_command.cpp
  cli/bench_sleeping.cpp
  cli/bench_scenes.cpp
  cli/lammps_peer.cpp
  cli/resolve_run.cpp
  cli/stored_heap.cpp
  cli/shard_progress.cpp
  cli/slurm_client.cpp
  cli/slurm_layout.cpp
  cli/slurm_scripts.cpp
  cli/submission_log.cpp
)
target_include_directories(sandpile_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_cli PUBLIC sandpile_engine sandpile_render CLI11::CLI11 fmt::fmt
  PRIVATE sandpile_study sandpile_scheduler sandpile_store sandpile_warnings)

# The `sandpile` executable is analysis/app/ (added by the top-level CMakeLists.txt last): it
# registers the commands of the sweep and of the analysis, so it sits above both.
