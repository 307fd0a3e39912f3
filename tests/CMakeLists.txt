# One GoogleTest executable per area; tests mirror the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

# sandpile_add_test(NAME SOURCES... LIBS libs... [LABELS labels...])
function(sandpile_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main sandpile_warnings)
  target_compile_definitions(${name} PRIVATE
    SANDPILE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SANDPILE_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    SANDPILE_BINARY="$<TARGET_FILE:sandpile>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# The sanitize preset leaves out tests/physics (whole piles, all labelled slow), which it would
# build only to skip.
set(areas engine golden stability analysis sweep)
if(SANDPILE_SLOW_TEST_TARGETS)
  list(APPEND areas physics)
endif()
foreach(area ${areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(SANDPILE_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
