# Tests of the engine: collisions, conservation, grains, scenes, steps, guards, measures.
sandpile_add_test(test_engine
  SOURCES
    test_collision.cpp
    test_conservation.cpp
    test_composite_grain.cpp
    test_scene_file.cpp
    test_time_step.cpp
    test_guards.cpp
    test_determinism.cpp
    test_sizes.cpp
    test_measure.cpp
    test_drop_csv.cpp
    test_sleeping.cpp
    test_waking.cpp
    test_wake_rules.cpp
    test_probe_measures.cpp
    test_effect_list.cpp
    test_grow_pile.cpp
    test_slope_lines.cpp
    state/test_grain_geometry.cpp
  LIBS sandpile_engine
  LABELS engine)

add_subdirectory(render)
