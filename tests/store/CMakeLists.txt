add_executable(crash_writer crash_writer.cc)
target_link_libraries(crash_writer PRIVATE acrl_options acrl_store)
set_target_properties(crash_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

acrl_add_test(test_study_database SOURCES test_study_database.cc LIBS acrl_store LABELS store)
target_compile_definitions(test_study_database PRIVATE ACRL_CRASH_WRITER="$<TARGET_FILE:crash_writer>")
add_dependencies(test_study_database crash_writer)
