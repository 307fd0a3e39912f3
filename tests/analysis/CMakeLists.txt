# Tests of analysis/: one file per header, test_NAME.cpp, in the folder of the source they test;
# all fast (the whole set runs in seconds). The grain geometry's are the engine's
# (tests/engine/state/test_grain_geometry.cpp).
sandpile_add_test(analysis_tests
  SOURCES
    cli/test_analyze_command.cpp
    test_block_average.cpp
    test_contact_overlaps.cpp
    test_discrete_lognormal.cpp
    test_discrete_power_law.cpp
    test_effective_exponent.cpp
    test_finite_size_scaling.cpp
    test_few_seeds.cpp
    test_flank_profile.cpp
    test_hurwitz_zeta.cpp
    test_integer_series_file.cpp
    test_lack_of_fit.cpp
    test_likelihood_ratio.cpp
    test_linear_fit.cpp
    test_log_binning.cpp
    test_no_measured_numbers.cpp
    test_plot.cpp
    test_power_law_bootstrap.cpp
    test_power_law_cutoff.cpp
    test_power_law_fit.cpp
    test_seeds_to_decide.cpp
    test_two_sample.cpp
    test_waiting_times.cpp
  LIBS sandpile_analysis
  LABELS analysis)

# The analyses that read a result database, when analysis/db is part of the build (it links the
# store, so the top level adds it after sweep/).
if(TARGET sandpile_analysis_db)
  sandpile_add_test(analysis_db_tests
    SOURCES
      db/test_accuracy.cpp
      db/test_db_analyses.cpp
      db/test_db_end_to_end.cpp
      db/test_sleeping_comparison.cpp
      db/test_db_statistics.cpp
    LIBS sandpile_analysis_db
    LABELS analysis)
endif()

# `sandpile reproduce` (analysis/reproduce): agreement rules, the figure table against the study
# files of studies/paper, and a tiny reproduction whose report regenerates identically.
if(TARGET sandpile_reproduce)
  sandpile_add_test(reproduce_tests
    SOURCES
      reproduce/test_agreement.cpp
      reproduce/test_figure_registry.cpp
      reproduce/test_report.cpp
      reproduce/test_shape_verdicts.cpp
      reproduce/test_why_exponent.cpp
      reproduce/test_why_integrator.cpp
      reproduce/test_why_steep.cpp
    LIBS sandpile_reproduce
    LABELS analysis)
endif()
