cmake_minimum_required(VERSION 3.25)
project(slipsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/slip_dependencies.cmake)

# Our own code: strict warnings, no FMA contraction (bit-identical trajectories across builds).
add_library(slip_options INTERFACE)
target_compile_options(slip_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -ffp-contract=off)
target_include_directories(slip_options INTERFACE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# the source path and version live in one generated header (not on every command line)
configure_file(cmake/slip_build_info.h.in ${CMAKE_BINARY_DIR}/generated/slip_build_info.h @ONLY)

# a compiler cache, when one is installed, for rebuilds and several checkouts
find_program(SLIP_CCACHE ccache)
if(SLIP_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SLIP_CCACHE})
endif()

enable_testing()
add_subdirectory(engine)
add_subdirectory(controllers)
add_subdirectory(tools)
add_subdirectory(tests)
