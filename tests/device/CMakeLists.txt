# tests of the Myo protocol, the BLE client and the mock BlueZ
acrl_add_test(test_myo_protocol SOURCES test_myo_protocol.cc LIBS acrl_device_protocol LABELS core)
acrl_add_test(test_emg_timeline SOURCES test_emg_timeline.cc LIBS acrl_device_protocol LABELS core)

if(ACRL_CORE_ONLY)
  return()
endif()

# The libFuzzer target of the Myo parsers, fuzz_myo_protocol.cc with its seeds in fuzz_corpus/,
# is built and run with the readers' targets (tests/fuzz/CMakeLists.txt).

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
  if(NOT ACRL_SANITIZE_THREAD)  # the TSan build runs the client's tests, not acrl-cli's
    add_dependencies(${name} acrl-cli)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS device TIMEOUT 90 DISCOVERY_TIMEOUT 60)
endfunction()
acrl_add_device_test(test_myo_no_adapter)
acrl_add_device_test(test_myo_mock_bluez)
