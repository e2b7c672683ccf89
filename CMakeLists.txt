cmake_minimum_required(VERSION 3.25)
project(MagBench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MAGBENCH_BUILD_TESTS "Build the Qt Test suites" ON)
option(MAGBENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MAGBENCH_FUZZ "Build the libFuzzer targets (clang only)" OFF)
# tst_package builds the Debian package and runs the programs installed from it: a Release build's
# test (./run.sh's sanitized and fuzz build turns it off).
option(MAGBENCH_PACKAGE_TEST "Test the Debian package (tst_package)" ON)
if(MAGBENCH_FUZZ)
    # The library too, so that the fuzzer sees the decoders' coverage.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort Sql LinguistTools)

# Each part's Simplified Chinese catalogue (resources/translations/magbench_PART_zh_CN.ts), built
# to a .qm embedded in the part under :/i18n. `cmake --build build --target update_translations`
# brings the .ts files up to date with the sources (new texts come in unfinished, for a
# translator); tst_translations fails while any is unfinished, stale or missing.
function(magbench_translations target part)
    qt_add_translations(${target}
        TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/magbench_${part}_zh_CN.ts
        RESOURCE_PREFIX /i18n
        LUPDATE_OPTIONS -locations none -no-obsolete
        LRELEASE_OPTIONS -silent)
endfunction()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
# Debian's GeographicLib ships no CMake package config: fall back to the library and header.
find_package(GeographicLib 2.0 CONFIG QUIET)
if(NOT TARGET GeographicLib::GeographicLib)
    find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
    find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/MagneticModel.hpp REQUIRED)
    add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
    set_target_properties(GeographicLib::GeographicLib PROPERTIES
        IMPORTED_LOCATION "${GEOGRAPHICLIB_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${GEOGRAPHICLIB_INCLUDE_DIR}")
endif()

include(cmake/Precompiled.cmake)
add_subdirectory(core)
add_subdirectory(report)
add_subdirectory(ui)
add_subdirectory(app)
# Install rules and the Debian package (CPack): packaging/README.md.
# `cmake --install` and CPack take what is built and build nothing: ./run.sh package builds the
# programs first, and a package made beside a running test suite must not rebuild its binaries.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
add_subdirectory(packaging)

if(MAGBENCH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
