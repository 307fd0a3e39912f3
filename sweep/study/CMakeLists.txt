# Study files: parsing, expansion into runs, run ids, and the read-only checks of `sandpile check`.
add_library(sandpile_study STATIC
  canonical_json.cpp
  derived_rules.cpp
  expand_runs.cpp
  run_identity.cpp
  scene_timing.cpp
  sha256.cpp
  study_check.cpp
  study_file.cpp
  study_identity.cpp
  sweep_table.cpp)
# Headers are included as "sweep/study/...", from the repository root.
target_include_directories(sandpile_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_compile_features(sandpile_study PUBLIC cxx_std_20)
# SHA-256 of the run ids comes from OpenSSL's libcrypto (libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# nlohmann-json parses the canonical parameters to say which ones changed (study_identity).
find_package(nlohmann_json REQUIRED)
target_link_libraries(sandpile_study
  PUBLIC sandpile_engine sandpile_store tomlplusplus::tomlplusplus fmt::fmt
  PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json sandpile_warnings)
# The model version enters every run id (run_identity.cpp refuses to build without it).
if("${SANDPILE_MODEL_VERSION}" STREQUAL "")
  message(FATAL_ERROR "SANDPILE_MODEL_VERSION is not set (top-level CMakeLists.txt)")
endif()
target_compile_definitions(sandpile_study PRIVATE SANDPILE_MODEL_VERSION=${SANDPILE_MODEL_VERSION})
