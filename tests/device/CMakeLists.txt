# tests of the Myo protocol, the BLE client and the mock BlueZ
acrl_add_test(test_myo_protocol SOURCES test_myo_protocol.cc LIBS acrl_device_protocol LABELS core)
acrl_add_test(test_emg_timeline SOURCES test_emg_timeline.cc LIBS acrl_device_protocol LABELS core)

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
