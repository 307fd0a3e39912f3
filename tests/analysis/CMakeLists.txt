# Tests of analysis/: one file per header; all fast (the whole set runs in seconds).
sandpile_add_test(analysis_tests
  SOURCES
    analyze_command_test.cpp
    block_average_test.cpp
    discrete_lognormal_test.cpp
    discrete_power_law_test.cpp
    hurwitz_zeta_test.cpp
    integer_series_file_test.cpp
    likelihood_ratio_test.cpp
    linear_fit_test.cpp
    log_binning_test.cpp
    plot_test.cpp
    power_law_bootstrap_test.cpp
    power_law_fit_test.cpp
    shape_test.cpp
    two_sample_test.cpp
    waiting_times_test.cpp
  LIBS sandpile_analysis
  LABELS analysis)

# The analyses that read a result database, when analysis/db is part of the build (it links the
# store, so the top level adds it after sweep/).
if(TARGET sandpile_analysis_db)
  sandpile_add_test(analysis_db_tests
    SOURCES
      accuracy_test.cpp
      db_analyses_test.cpp
      db_end_to_end_test.cpp
      sleeping_comparison_test.cpp
      db_statistics_test.cpp
    LIBS sandpile_analysis_db
    LABELS analysis)
endif()

# `sandpile reproduce` (analysis/reproduce): agreement rules, the figure table against the study
# files of studies/paper, and a tiny reproduction whose report regenerates identically.
if(TARGET sandpile_reproduce)
  sandpile_add_test(reproduce_tests
    SOURCES
      reproduce/agreement_test.cpp
      reproduce/figure_registry_test.cpp
      reproduce/report_test.cpp
      reproduce/shape_verdicts_test.cpp
    LIBS sandpile_reproduce
    LABELS analysis)
endif()
