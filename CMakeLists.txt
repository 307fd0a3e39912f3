# sandpile: molecular-dynamics sandpiles after Buchholtz & Pöschel (Physica A 202, 1994).
cmake_minimum_required(VERSION 3.25)
project(sandpile VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SANDPILE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SANDPILE_MPI "Build the MPI task farm (sandpile run --mpi)" ON)
option(SANDPILE_TESTS "Build the test suite" ON)
option(SANDPILE_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(SANDPILE_SLOW_TEST_TARGETS
  "Build the test executables every test of which is slow or needs a cluster (tests/physics, test_slurm)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(SANDPILE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Warnings as errors on our own targets only; dependencies come in as system headers.
add_library(sandpile_warnings INTERFACE)
target_compile_options(sandpile_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

if(SANDPILE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The model version enters every run id: bump it when a change alters results (what each
# version changed: studies/sleeping/README.md, "Model versions").
set(SANDPILE_MODEL_VERSION 9)
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SANDPILE_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SANDPILE_GIT_DESCRIBE)
  set(SANDPILE_GIT_DESCRIBE "unknown")
endif()

add_subdirectory(engine)
foreach(part analysis sweep)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The database-backed analyses need both the analysis library and the store.
if(EXISTS ${CMAKE_SOURCE_DIR}/analysis/db/CMakeLists.txt)
  add_subdirectory(analysis/db)
endif()
# `sandpile reproduce` (the paper figure by figure) builds on all of the above.
add_subdirectory(analysis/reproduce)
# The executable wires the commands of all of the above.
add_subdirectory(analysis/app)

if(SANDPILE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
