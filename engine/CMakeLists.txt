# The single-pile engine: state, neighbours, effects, integrators, scenes, protocols, measures.
add_library(sandpile_engine STATIC
  state/rng.cpp
  state/disks.cpp
  state/world.cpp
  state/platform.cpp
  state/grain_builder.cpp
  state/grain_geometry.cpp
  state/snapshot_of.cpp
  neighbors/verlet_list.cpp
  parallel/worker_team.cpp
  neighbors/pair_adjacency.cpp
  effects/sleep_state.cpp
  integrate/integrator.cpp
  integrate/time_step.cpp
  integrate/step_choice.cpp
  scene/pair_kinds.cpp
  scene/effect_rules.cpp
  protocol/catalogue.cpp
  protocol/catalogue_awake.cpp
  protocol/catalogue_sleeping.cpp
  scene/table_reader.cpp
  scene/scene_file.cpp
  protocol/drop_placement.cpp
  protocol/explicit_bodies.cpp
  measure/grow_pile.cpp
  measure/surface_profile.cpp
  measure/heap_measures.cpp
  measure/drop_measurement.cpp
  measure/drop_csv.cpp
  measure/slope_lines.cpp
  measure/restitution.cpp
  measure/energy_drift.cpp
  measure/state_interpolation.cpp
)
# The three heaviest sources (the kernels of every effect set, and Eigen's eigensolver) stay
# out of unity batches, so that they compile side by side rather than one after another.
set_source_files_properties(protocol/catalogue_awake.cpp protocol/catalogue_sleeping.cpp
                            integrate/time_step.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(sandpile_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_engine PUBLIC Eigen3::Eigen GSL::gsl fmt::fmt tomlplusplus::tomlplusplus Threads::Threads
                      PRIVATE sandpile_warnings)
target_compile_definitions(sandpile_engine PUBLIC EIGEN_NO_DEBUG)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
