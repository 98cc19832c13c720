# One GoogleTest executable per test file, registered with ctest through gtest_discover_tests.
# Labels: "core" for the pure-C++ engine suites (run again under the sanitizers in CI),
# "cli" for tests that drive the built acrl-cli.
include(GoogleTest)

function(acrl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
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

add_subdirectory(faults)  # first: every test may preload its full disk
add_subdirectory(learning)
add_subdirectory(task)
add_subdirectory(signals)
add_subdirectory(emg)
add_subdirectory(study)
add_subdirectory(stats)
add_subdirectory(io)
add_subdirectory(batch)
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

# Style: no function of the widgets (ui/) or the applications (app/) is longer than 80 lines.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT ACRL_CORE_ONLY)
  add_test(NAME style_function_length
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/long_functions.py --max 80
                   ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/app)
  set_tests_properties(style_function_length PROPERTIES LABELS style)
endif()
