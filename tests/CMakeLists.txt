# One GoogleTest executable per test file, registered with ctest through gtest_discover_tests.
# Labels: "core" for the pure-C++ engine suites, "store" and "ui" (all three run again under
# ASan+UBSan in CI), "cli" for tests that drive the built acrl-cli, "threads" (below).
include(GoogleTest)

# The threaded parts' suites, run again under ThreadSanitizer in CI (label "threads" in that
# build, and the target threaded_tests below): the session runner and its step thread, the
# database writer, the batch runner, and the sweep runner with its claim refresher. The arm
# view's worker (test_arm_view) and the Myo client over the mock BlueZ (test_myo_mock_bluez) are
# built by threaded_tests too; dev.sh selects their tests by name.
set(ACRL_THREADED_TESTS test_session test_step_thread test_study_database test_batch_runner
    test_sweep_runner test_power_sweep)

function(acrl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  # in the TSan build, "threads" alone: gtest_discover_tests flattens a list of labels, so that
  # only a test's first label reaches ctest
  if(ACRL_SANITIZE_THREAD AND name IN_LIST ACRL_THREADED_TESTS)
    set(T_LABELS threads)
  endif()
  if(ACRL_CORE_ONLY AND NOT "core" IN_LIST T_LABELS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE acrl_options ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ACRL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ACRL_CLI_PATH="$<$<TARGET_EXISTS:acrl-cli>:$<TARGET_FILE:acrl-cli>>"
    ACRL_FULL_DISK_LIB="${CMAKE_BINARY_DIR}/tests/$<TARGET_FILE_NAME:acrl_full_disk>"
    ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# Sanitizer builds: every test runs with the options and suppressions of tests/sanitizers/
if(ACRL_SANITIZE OR ACRL_SANITIZE_THREAD)
  set(ACRL_SANITIZER_KIND "ASan+UBSan")
  if(ACRL_SANITIZE_THREAD)
    set(ACRL_SANITIZER_KIND "TSan")
  endif()
  configure_file(sanitizers/ctest_environment.cmake.in sanitizer_environment.cmake @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_environment.cmake)
endif()

add_subdirectory(faults)  # first: every test may preload its full disk
add_subdirectory(learning)
add_subdirectory(task)
add_subdirectory(signals)
add_subdirectory(human)
add_subdirectory(emg)
add_subdirectory(study)
add_subdirectory(stats)
add_subdirectory(io)
add_subdirectory(batch)
add_subdirectory(sweep)
add_subdirectory(power)
if(NOT ACRL_CORE_ONLY)
  add_subdirectory(cli)
endif()
add_subdirectory(render)
add_subdirectory(robot)
add_subdirectory(device)
if(NOT ACRL_CORE_ONLY)
  add_subdirectory(ui)
endif()
add_subdirectory(session)
if(NOT ACRL_CORE_ONLY)
  add_subdirectory(store)
endif()
if(NOT ACRL_CORE_ONLY)
  add_subdirectory(analysis)
endif()
add_subdirectory(cluster)  # sweeps on Slurm, and the one-node cluster of its test
add_subdirectory(docs)  # the README's commands, the command-line reference, the man pages
# the Debian package of the Release build (label package): not of a sanitizer build
if(NOT ACRL_CORE_ONLY AND NOT ACRL_SANITIZE AND NOT ACRL_SANITIZE_THREAD)
  add_subdirectory(package)
endif()
# the libFuzzer targets, built with clang: only in the plain build (they carry their own
# sanitizers)
if(NOT ACRL_CORE_ONLY AND NOT ACRL_SANITIZE AND NOT ACRL_SANITIZE_THREAD)
  add_subdirectory(fuzz)
endif()

# the ThreadSanitizer build compiles only these (cmake --build build-tsan --target threaded_tests)
if(ACRL_SANITIZE_THREAD)
  add_custom_target(threaded_tests)
  add_dependencies(threaded_tests ${ACRL_THREADED_TESTS} test_arm_view test_myo_mock_bluez)
endif()

# Style (label "style"): no function of the widgets (ui/) or the applications (app/) is longer
# than 80 lines; every tracked C++ file is as clang-format (version 14, the root's .clang-format)
# leaves it, and no line is wider than 100 columns. tools/check_style.py prints what is at fault.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT ACRL_CORE_ONLY)
  add_test(NAME style_function_length
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/long_functions.py --max 80
                   ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/app)
  # not found: the test runs and fails saying so, rather than the check going missing
  find_program(ACRL_CLANG_FORMAT NAMES clang-format-14 clang-format)
  if(NOT ACRL_CLANG_FORMAT)
    set(ACRL_CLANG_FORMAT "")
  endif()
  add_test(NAME style_clang_format
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_style.py --format
                   "--clang-format=${ACRL_CLANG_FORMAT}" --source ${PROJECT_SOURCE_DIR})
  add_test(NAME style_line_length
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_style.py --columns 100
                   --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(style_function_length style_clang_format style_line_length
                       PROPERTIES LABELS style)
endif()
