# The SQLite result store: connection layer, schema, the scheduler's ResultStore, read-only
# query and export, and the merge of shard files.
add_library(sandpile_store STATIC
  drop_table.cpp
  forget.cpp
  merge.cpp
  open_failure.cpp
  query.cpp
  read_interrupt.cpp
  read_only_location.cpp
  result_store.cpp
  result_store_data.cpp
  schema.cpp
  snapshot_codec.cpp
  sqlite_db.cpp
  statement.cpp
  stored_study.cpp
  timestamps.cpp)
# Headers are included as "sweep/store/..." and "engine/measure/...", from the repository root.
target_include_directories(sandpile_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_compile_features(sandpile_store PUBLIC cxx_std_20)
target_link_libraries(sandpile_store PUBLIC SQLite::SQLite3 Threads::Threads fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE sandpile_warnings)
