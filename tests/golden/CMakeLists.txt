# Golden force tables (README.md): forces, torques and energies of fixed configurations per
# effect, compared with the stored tables. Its own main, for --regenerate.
add_executable(test_golden_forces test_golden_forces.cpp)
target_link_libraries(test_golden_forces PRIVATE sandpile_engine GTest::gtest sandpile_warnings)
target_compile_definitions(test_golden_forces PRIVATE SANDPILE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_golden_forces DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "golden")
# The one way to rewrite the tables, after a change meant to alter a law.
add_custom_target(regenerate-golden
  COMMAND test_golden_forces --regenerate
  DEPENDS test_golden_forces
  COMMENT "Rewriting tests/golden/forces/*.txt"
  VERBATIM)
