# Study files: expansion, run identity, derived rules, broken files, and the read-only check.
sandpile_add_test(test_study
  SOURCES
    study_test_support.cpp
    test_sha256.cpp
    test_canonical_json.cpp
    test_expansion.cpp
    test_run_ids.cpp
    test_derived.cpp
    test_broken_studies.cpp
    test_non_finite_values.cpp
    test_check.cpp
  LIBS sandpile_study)
