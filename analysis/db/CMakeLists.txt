# analysis/db: the analyses that read a result database (slope, shape, mass, avalanches from
# runs). A separate target because it links the store, which the top level adds after analysis/.
add_library(sandpile_analysis_db STATIC
  accuracy_command.cpp
  accuracy_source.cpp
  accuracy_table.cpp
  analysis_record.cpp
  avalanche_source.cpp
  db_command.cpp
  mass_command.cpp
  mass_series.cpp
  overlaps_command.cpp
  register_db_analyses.cpp
  results_reader.cpp
  shape_command.cpp
  shape_fit.cpp
  slope_against_shape.cpp
  sleeping_command.cpp
  sleeping_comparison.cpp
  slope_command.cpp
  slope_ensemble.cpp
  slope_statistics.cpp
)
target_link_libraries(sandpile_analysis_db
  PUBLIC sandpile_analysis sandpile_store
  PRIVATE sandpile_study sandpile_warnings)
