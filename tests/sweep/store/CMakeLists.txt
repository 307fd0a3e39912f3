# The result store's tests: real SQLite files in a temporary directory.
find_package(Threads REQUIRED)
sandpile_add_test(test_store
  SOURCES
    store_test_support.cpp
    test_sqlite_db.cpp
    test_schema.cpp
    test_drop_table.cpp
    test_snapshot_codec.cpp
    test_result_store.cpp
    test_claims.cpp
    test_query.cpp
    test_json_dump.cpp
    test_merge.cpp
    test_forget.cpp
  LIBS sandpile_store GTest::gmock Threads::Threads)
