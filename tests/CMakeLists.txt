find_package(Qt6 REQUIRED COMPONENTS Gui Test)
# A sanitized build runs several times slower: its timeouts are scaled (./run.sh sets 4).
set(MAGBENCH_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's timeout")
function(magbench_timeout seconds out)
    math(EXPR scaled "${seconds} * ${MAGBENCH_TIMEOUT_SCALE}")
    set(${out} ${scaled} PARENT_SCOPE)
endfunction()
set(CMAKE_AUTOMOC ON)

# One Qt Test suite per file; each links the library target and never re-lists its sources.
function(magbench_test name)
    add_executable(${name} ${name}.cpp ${ARGN})
    target_link_libraries(${name} PRIVATE magbench_core Qt6::Test)
    target_compile_definitions(${name} PRIVATE
        MAGBENCH_CLI="$<TARGET_FILE:magbench-cli>"
        MAGBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME ${name} COMMAND ${name})
    # The user's data directory (the default history database) is the build's, not the home's.
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
        "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-data-home")
endfunction()
magbench_timeout(120 T_120)
magbench_timeout(240 T_240)
magbench_timeout(300 T_300)
magbench_timeout(400 T_400)

magbench_test(tst_paper_model)
magbench_test(tst_simulator)
magbench_test(tst_shake_analysis)
magbench_test(tst_attitude_shake)
add_dependencies(tst_attitude_shake magbench-cli)
magbench_test(tst_live_traces)
magbench_test(tst_reference_fit)
magbench_test(tst_paper_reproduction)
magbench_test(tst_csv)
magbench_test(tst_scalar_fit)
magbench_test(tst_wmm)
magbench_test(tst_calibration)
magbench_test(tst_model_choice)
magbench_test(tst_view_state)
magbench_test(tst_profile)
magbench_test(tst_real_recordings)
magbench_test(tst_uncertainty)
add_dependencies(tst_uncertainty magbench-cli)
set_tests_properties(tst_uncertainty PROPERTIES TIMEOUT ${T_300})
magbench_test(tst_collection_session)
magbench_test(tst_calibration_session)
magbench_test(tst_device_link)
magbench_test(tst_decoders)
magbench_test(tst_hmr2300)
magbench_test(tst_calibration_packet)
magbench_test(tst_protocol_detection)
# Issue 25: the MAVLink codec and decoder.
magbench_test(tst_mavlink MavlinkTestSupport.h)
magbench_test(tst_mavlink_decoder MavlinkTestSupport.h)
# MagBench's MAVLink codec against node-mavlink (issue 25); ./run.sh build installs the peer.
find_program(MAGBENCH_NODE_EXECUTABLE NAMES node nodejs)
magbench_test(tst_mavlink_peer MavlinkPeerSupport.h MavlinkPeerTraits.h)
target_compile_definitions(tst_mavlink_peer PRIVATE MAGBENCH_NODE="${MAGBENCH_NODE_EXECUTABLE}"
    MAGBENCH_MAVLINK_PEER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mavlink-peer")
# The simulated flight controller (issue 25): parameters, faults, rates, its own correction.
magbench_test(tst_mavlink_vehicle MavlinkVehicleTestSupport.h)
add_dependencies(tst_mavlink_vehicle magbench-cli)
magbench_test(tst_cli)
add_dependencies(tst_cli magbench-cli)
# write and record over ptys, and the window's own command line.
magbench_test(tst_cli_device)
add_dependencies(tst_cli_device magbench-cli magbench)
target_compile_definitions(tst_cli_device PRIVATE MAGBENCH_GUI="$<TARGET_FILE:magbench>")
magbench_test(tst_parameter_writer DeviceTestSupport.h)
magbench_test(tst_cli_vehicle)
add_dependencies(tst_cli_vehicle magbench-cli)
set_tests_properties(tst_cli_vehicle PROPERTIES TIMEOUT ${T_300})
# The window as a flight controller's ground station (issue 25), against serve-sim's vehicle.
magbench_test(tst_gui_vehicle GuiTestSupport.h)
target_link_libraries(tst_gui_vehicle PRIVATE magbench_ui magbench_report)
add_dependencies(tst_gui_vehicle magbench-cli)
set_tests_properties(tst_gui_vehicle PROPERTIES TIMEOUT ${T_120})
magbench_test(tst_export ExportTestSupport.h)
magbench_test(tst_export_safety ExportTestSupport.h)
# Malformed recordings, profiles and flags through the real command line, as a table.
magbench_test(tst_bad_input)
add_dependencies(tst_bad_input magbench-cli)
# The second hardening round (issue 23): a fake firmware, outputs aimed at inputs, hostile values.
# Issue 24: sensor types and their gates, as found and as left.
magbench_test(tst_sensor_line)
add_dependencies(tst_sensor_line magbench-cli)
# Its line runs three collections in real time (longer under the sanitizers).
set_tests_properties(tst_sensor_line PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-data-home;QTEST_FUNCTION_TIMEOUT=900000")
magbench_test(tst_hardening)
add_dependencies(tst_hardening magbench-cli magbench)
target_compile_definitions(tst_hardening PRIVATE MAGBENCH_GUI="$<TARGET_FILE:magbench>")
magbench_test(tst_cli_export)
add_dependencies(tst_cli_export magbench-cli)
# Both command lines in Simplified Chinese (--lang zh_CN, LANG), and --json unchanged by it.
magbench_test(tst_cli_i18n)
add_dependencies(tst_cli_i18n magbench-cli magbench)
target_compile_definitions(tst_cli_i18n PRIVATE MAGBENCH_GUI="$<TARGET_FILE:magbench>")

# The calibration history on SQLite and on a real PostgreSQL server, which the pg fixture starts
# before tst_history and stops after it (tests/pg/pg-fixture.sh; the spec lands in pg/spec).
magbench_test(tst_history HistoryTestSupport.h)
# Eight magbench-cli processes save into a database none has opened yet (issue 23).
add_dependencies(tst_history magbench-cli)
set(MAGBENCH_PG_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/pg)
add_test(NAME pg_start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pg/pg-fixture.sh start
    ${MAGBENCH_PG_FIXTURE_DIR})
add_test(NAME pg_stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pg/pg-fixture.sh stop
    ${MAGBENCH_PG_FIXTURE_DIR})
set_tests_properties(pg_start PROPERTIES FIXTURES_SETUP pg TIMEOUT ${T_240})
set_tests_properties(pg_stop PROPERTIES FIXTURES_CLEANUP pg TIMEOUT ${T_120})
set_tests_properties(tst_history PROPERTIES FIXTURES_REQUIRED pg TIMEOUT ${T_300}
    ENVIRONMENT_MODIFICATION "MAGBENCH_TEST_PG_SPEC_FILE=set:${MAGBENCH_PG_FIXTURE_DIR}/spec")
magbench_test(tst_cli_history)
add_dependencies(tst_cli_history magbench-cli)
# The lot statistics and due dates (issue 24) on both backends, through the library, magbench-cli
# and the window's Statistics tab.
magbench_test(tst_history_stats HistoryTestSupport.h HistoryStatsTestSupport.h GuiTestSupport.h)
target_link_libraries(tst_history_stats PRIVATE magbench_ui magbench_report)
add_dependencies(tst_history_stats magbench-cli)
set_tests_properties(tst_history_stats PROPERTIES FIXTURES_REQUIRED pg TIMEOUT ${T_300}
    ENVIRONMENT_MODIFICATION "MAGBENCH_TEST_PG_SPEC_FILE=set:${MAGBENCH_PG_FIXTURE_DIR}/spec")
# One history for every bench (issue 24): 8 benches × 50 saves at once, a server killed during
# saves (its own, started by the test), a version-1 history migrated, the bench settings' history.
magbench_test(tst_shared_history HistoryTestSupport.h)
add_dependencies(tst_shared_history magbench-cli)
set_tests_properties(tst_shared_history PROPERTIES FIXTURES_REQUIRED pg TIMEOUT ${T_400}
    ENVIRONMENT_MODIFICATION "MAGBENCH_TEST_PG_SPEC_FILE=set:${MAGBENCH_PG_FIXTURE_DIR}/spec")

# The calibration certificate: pages, PDF and text; then through magbench-cli.
magbench_test(tst_report ReportTestSupport.h)
target_link_libraries(tst_report PRIVATE magbench_report)
magbench_test(tst_report_i18n ReportTestSupport.h)
target_link_libraries(tst_report_i18n PRIVATE magbench_report)
# The certificate's uncertainty budget and decision rule, on calibrations by magbench-cli.
magbench_test(tst_report_budget ReportTestSupport.h TestSupport.h GuiTestSupport.h)
target_link_libraries(tst_report_budget PRIVATE magbench_ui magbench_report)
add_dependencies(tst_report_budget magbench-cli)
magbench_test(tst_cli_report)
add_dependencies(tst_cli_report magbench-cli)

# The window, offscreen.
add_executable(tst_gui tst_gui.cpp)
target_link_libraries(tst_gui PRIVATE magbench_ui Qt6::Test)
target_compile_definitions(tst_gui PRIVATE MAGBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME tst_gui COMMAND tst_gui)
set_tests_properties(tst_gui PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT ${T_300})
# The window as a bench must be (guards, sessions, reference, verdict), and its link's words.
foreach(suite tst_gui_outputs tst_gui_session tst_gui_work tst_gui_link tst_gui_help tst_gui_results
        tst_gui_cloud tst_gui_plots tst_gui_i18n tst_gui_history tst_gui_window tst_gui_line)
    add_executable(${suite} ${suite}.cpp GuiTestSupport.h)
    target_link_libraries(${suite} PRIVATE magbench_ui magbench_report Qt6::Test)
    target_compile_definitions(${suite} PRIVATE MAGBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME ${suite} COMMAND ${suite})
    set_tests_properties(${suite} PROPERTIES ENVIRONMENT
        "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-data-home" TIMEOUT ${T_400})
endforeach()
# The window's shared history, out of reach and back, on the pg fixture's server.
set_tests_properties(tst_gui_history PROPERTIES FIXTURES_REQUIRED pg
    ENVIRONMENT_MODIFICATION "MAGBENCH_TEST_PG_SPEC_FILE=set:${MAGBENCH_PG_FIXTURE_DIR}/spec")
# Line mode (issue 24) reads the program's --help too.
target_compile_definitions(tst_gui_line PRIVATE MAGBENCH_GUI="$<TARGET_FILE:magbench>")
add_dependencies(tst_gui_line magbench)
# The 3-D view's suite runs the program too (--tab, --dialog).
target_compile_definitions(tst_gui_cloud PRIVATE MAGBENCH_GUI="$<TARGET_FILE:magbench>")
add_dependencies(tst_gui_cloud magbench)
# The window in Chinese reads its charts' titles and legends, and runs the program (--lang).
find_package(Qt6 REQUIRED COMPONENTS Charts)
target_link_libraries(tst_gui_i18n PRIVATE Qt6::Charts)
target_compile_definitions(tst_gui_i18n PRIVATE MAGBENCH_GUI="$<TARGET_FILE:magbench>")
add_dependencies(tst_gui_i18n magbench)

# The translations: complete, current, and no prose literal left unmarked.
magbench_test(tst_translations)
target_compile_definitions(tst_translations PRIVATE MAGBENCH_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")

# The Debian package: made by CPack into a temporary folder, unpacked, its programs run from there
# with no MAGBENCH_* variable and the working directory elsewhere, then lintian,
# desktop-file-validate and appstreamcli (packaging/README.md). A Release build's test: not in a
# sanitized or fuzz build. It reads build/bin (CPack's install step copies from it, into its own
# staging folder) and writes nothing in the build tree, so it runs beside the others; it takes
# about a minute, most of it lintian's.
if(MAGBENCH_PACKAGE_TEST AND NOT MAGBENCH_FUZZ AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_executable(tst_package tst_package.cpp TestSupport.h)
    target_link_libraries(tst_package PRIVATE magbench_core Qt6::Gui Qt6::Test)
    target_compile_definitions(tst_package PRIVATE
        MAGBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MAGBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(tst_package magbench magbench-cli magbench_packaging_files)
    add_test(NAME tst_package COMMAND tst_package)
    magbench_timeout(900 T_900)
    set_tests_properties(tst_package PROPERTIES TIMEOUT ${T_900})
endif()

# Every suite speaks English unless it asks for another language, whatever the machine's locale.
get_property(magbench_all_tests DIRECTORY PROPERTY TESTS)
foreach(t ${magbench_all_tests})
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT_MODIFICATION
        "LANGUAGE=unset:" "LC_ALL=unset:" "LC_MESSAGES=unset:" "LANG=set:C.UTF-8")
endforeach()

# The suites share two precompiled sets (cmake/Precompiled.cmake): one for those of the engine,
# one for those of the window. Each donor has only definitions every suite of its kind has too.
if(MAGBENCH_PCH)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pch_donor.cpp "// the precompiled headers' donor\n")
    add_library(magbench_tests_pch_core OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch_donor.cpp)
    target_link_libraries(magbench_tests_pch_core PRIVATE magbench_core)
    magbench_pch(magbench_tests_pch_core CORE)
    add_library(magbench_tests_pch_widgets OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch_donor.cpp)
    target_link_libraries(magbench_tests_pch_widgets PRIVATE magbench_ui)
    magbench_pch(magbench_tests_pch_widgets WIDGETS)
    get_property(magbench_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${magbench_test_targets})
        if(NOT t MATCHES "^tst_")
            continue()
        endif()
        get_target_property(libs ${t} LINK_LIBRARIES)
        if("magbench_ui" IN_LIST libs)
            magbench_pch_reuse(${t} magbench_tests_pch_widgets)
        else()
            magbench_pch_reuse(${t} magbench_tests_pch_core)
        endif()
    endforeach()
endif()

if(MAGBENCH_FUZZ)
    add_subdirectory(fuzz)
endif()

if(MAGBENCH_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
