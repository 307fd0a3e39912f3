# analysis/: fits and their uncertainties, plots, and the `analyze` subcommand. The grain
# geometry (shape value, density rule) is the engine's (engine/state/grain_geometry.hpp).
add_library(sandpile_analysis STATIC
  block_average.cpp
  contact_overlaps.cpp
  discrete_exponential.cpp
  discrete_lognormal.cpp
  discrete_power_law.cpp
  effective_exponent.cpp
  finite_size_scaling.cpp
  few_seeds.cpp
  flank_profile.cpp
  hurwitz_zeta.cpp
  integer_series_file.cpp
  lack_of_fit.cpp
  likelihood_ratio.cpp
  linear_fit.cpp
  log_binning.cpp
  plot.cpp
  power_law_bootstrap.cpp
  power_law_cutoff.cpp
  power_law_fit.cpp
  power_law_report.cpp
  replicates.cpp
  seeds_to_decide.cpp
  two_sample.cpp
  trajectory_error.cpp
  waiting_times.cpp
  cli/analyze_command.cpp
  cli/avalanches_command.cpp
  cli/geometry_command.cpp
)
# Headers are included as "analysis/xxx.hpp" from the repository root.
target_include_directories(sandpile_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sandpile_analysis
  PUBLIC sandpile_engine GSL::gsl Eigen3::Eigen fmt::fmt Threads::Threads CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json sandpile_warnings)
