foreach(name csv json number_format text_file output_folder content_hash text_buffer)
  acrl_add_test(test_${name} SOURCES test_${name}.cc LIBS acrl_io LABELS core)
endforeach()
acrl_add_test(test_script_files SOURCES test_script_files.cc LIBS acrl_signals LABELS core)

# The same tests of the formatter built without SSE2, as on other processors: its digits then
# come from the word-at-a-time path (ACRL_NUMBER_FORMAT_PORTABLE), which must write the same.
if(NOT ACRL_SANITIZE_THREAD)
  add_executable(test_number_format_portable test_number_format.cc
                                             ${PROJECT_SOURCE_DIR}/core/io/number_format.cc)
  target_compile_definitions(test_number_format_portable PRIVATE ACRL_NUMBER_FORMAT_PORTABLE)
  target_link_libraries(test_number_format_portable PRIVATE acrl_options GTest::gtest
                                                            GTest::gtest_main)
  set_target_properties(test_number_format_portable PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                               ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(test_number_format_portable TEST_PREFIX "Portable." PROPERTIES LABELS core
                       DISCOVERY_TIMEOUT 60)
endif()
