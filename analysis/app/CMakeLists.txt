# The `sandpile` executable: main (the composition root) with the commands of the sweep
# (sweep/cli/) and of the analysis. It lives on the top floor (the analysis, which already builds
# on the sweep), so that every include runs down: engine <- sweep <- analysis.
set(cli ${PROJECT_SOURCE_DIR}/sweep/cli)
add_executable(sandpile main.cpp ${cli}/check_command.cpp ${cli}/run_command.cpp
  ${cli}/store_commands.cpp ${cli}/drops_so_far.cpp ${cli}/forget_command.cpp ${cli}/cost_rate.cpp
  ${cli}/cost_guard.cpp ${cli}/unexpected_arguments.cpp ${cli}/submit_command.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(sandpile PRIVATE sandpile_cli sandpile_study sandpile_scheduler sandpile_store
  nlohmann_json::nlohmann_json sandpile_warnings)
if(TARGET sandpile_analysis)
  target_link_libraries(sandpile PRIVATE sandpile_analysis)
  target_compile_definitions(sandpile PRIVATE SANDPILE_HAVE_ANALYSIS=1)
endif()
# The database analyses, when analysis/db is part of the build.
if(TARGET sandpile_analysis_db)
  target_link_libraries(sandpile PRIVATE sandpile_analysis_db)
  target_compile_definitions(sandpile PRIVATE SANDPILE_HAVE_ANALYSIS_DB=1)
endif()
target_link_libraries(sandpile PRIVATE sandpile_reproduce)
set_target_properties(sandpile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(sandpile PRIVATE SANDPILE_VERSION="${PROJECT_VERSION}+${SANDPILE_GIT_DESCRIBE}")
