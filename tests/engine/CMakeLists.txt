# Tests of the engine, in folders that mirror engine/: the effects (contact laws, sleeping), the
# integrators and the step, the measures, the protocol (drops, guards, determinism), scene files,
# threads inside a pile and the grain state.
sandpile_add_test(test_engine
  SOURCES
    effects/test_collision.cpp
    effects/test_contact_options.cpp
    effects/test_effect_list.cpp
    effects/test_new_effects.cpp
    effects/test_sleeping.cpp
    effects/test_wake_rules.cpp
    effects/test_waking.cpp
    integrate/test_conservation.cpp
    integrate/test_gear_lanes.cpp
    integrate/test_time_step.cpp
    measure/test_drop_csv.cpp
    measure/test_grow_pile.cpp
    measure/test_measure.cpp
    measure/test_probe_measures.cpp
    measure/test_slope_lines.cpp
    neighbors/test_verlet_list.cpp
    parallel/test_split_contacts.cpp
    parallel/test_threads_same_bits.cpp
    parallel/test_worker_team.cpp
    protocol/test_cut_drops.cpp
    protocol/test_determinism.cpp
    protocol/test_guards.cpp
    protocol/test_sizes.cpp
    scene/test_scene_file.cpp
    state/test_composite_grain.cpp
    state/test_grain_geometry.cpp
  LIBS sandpile_engine
  LABELS engine)

add_subdirectory(render)
