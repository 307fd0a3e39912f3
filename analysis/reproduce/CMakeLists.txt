# analysis/reproduce: `sandpile reproduce`, the paper figure by figure (issue #7). It sits on
# top of everything (studies, scheduler, store, database analyses, renderer), so the top level
# adds it last.
add_library(sandpile_reproduce STATIC
  agreement.cpp
  fig_piles.cpp
  fig_platform.cpp
  fig_shape.cpp
  figure_registry.cpp
  follow_up_registry.cpp
  pile_size_effect.cpp
  report_parts.cpp
  report_writer.cpp
  reproduce_command.cpp
  shape_verdicts.cpp
  study_runner.cpp
  why_exponent.cpp
  why_integrator.cpp
  why_round.cpp
  why_steep.cpp
  follow_up_source.cpp
)
target_link_libraries(sandpile_reproduce
  PUBLIC sandpile_analysis_db sandpile_study sandpile_scheduler sandpile_store sandpile_render
         CLI11::CLI11 fmt::fmt
  PRIVATE sandpile_warnings)
target_compile_definitions(sandpile_reproduce
  PRIVATE SANDPILE_VERSION="${PROJECT_VERSION}+${SANDPILE_GIT_DESCRIBE}")
