# tests of the Myo protocol, the BLE client and the mock BlueZ
acrl_add_test(test_myo_protocol SOURCES test_myo_protocol.cc LIBS acrl_device_protocol LABELS core)
acrl_add_test(test_emg_timeline SOURCES test_emg_timeline.cc LIBS acrl_device_protocol LABELS core)

if(ACRL_CORE_ONLY)
  return()
endif()

# The libFuzzer target is built with clang (Debian's clang + libclang-rt-14-dev), whatever
# compiler builds the rest, straight from the parser sources; the test is a 15 s fuzz run that
# starts from the seed inputs in fuzz_corpus/ (new inputs go to the build folder).
find_program(ACRL_CLANGXX NAMES clang++-14 clang++)
if(ACRL_CLANGXX)
  set(fuzz_bin ${CMAKE_BINARY_DIR}/tests/fuzz_myo_protocol)
  set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_myo_protocol.cc
      ${PROJECT_SOURCE_DIR}/core/device/myo_protocol.cc ${PROJECT_SOURCE_DIR}/core/device/emg_timeline.cc)
  add_custom_command(
    OUTPUT ${fuzz_bin}
    COMMAND ${ACRL_CLANGXX} -std=c++17 -O1 -g -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR}
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined ${fuzz_sources} -o ${fuzz_bin}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/tests/fuzz_corpus
    DEPENDS ${fuzz_sources} ${PROJECT_SOURCE_DIR}/core/device/myo_protocol.h
            ${PROJECT_SOURCE_DIR}/core/device/emg_timeline.h
    COMMENT "Building the Myo protocol fuzz target with clang")
  add_custom_target(fuzz_myo_protocol ALL DEPENDS ${fuzz_bin})
  add_test(NAME fuzz_myo_protocol
           COMMAND ${fuzz_bin} -max_total_time=15 -seed=1 -print_final_stats=1
                   ${CMAKE_BINARY_DIR}/tests/fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus)
  set_tests_properties(fuzz_myo_protocol PROPERTIES LABELS fuzz TIMEOUT 120)
else()
  message(WARNING "clang++ not found: the Myo protocol fuzz test is not built (dev.sh installs clang)")
endif()

# The Bluetooth LE client. test_myo_no_adapter runs it on this computer as it is (no adapter);
# test_myo_mock_bluez runs it, and acrl-cli myo, over QtBluetooth's BlueZ D-Bus backend against
# mock_bluez.py on a private dbus-daemon (see README.md here). Label "device"; each test runs
# in its own process (Qt opens the system bus once per process), a few seconds each.
function(acrl_add_device_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE acrl_options acrl_device_myo acrl_emg acrl_io Qt6::Test
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ACRL_CLI_PATH="$<TARGET_FILE:acrl-cli>"
                             ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(${name} acrl-cli)
  gtest_discover_tests(${name} PROPERTIES LABELS device TIMEOUT 90 DISCOVERY_TIMEOUT 60)
endfunction()
acrl_add_device_test(test_myo_no_adapter)
acrl_add_device_test(test_myo_mock_bluez)
