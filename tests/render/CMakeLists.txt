acrl_add_test(test_arm_renderer SOURCES test_arm_renderer.cc LIBS acrl_render LABELS core)

# tests/sanitizers/lsan.supp becomes a string literal the test returns from __lsan_default_suppressions().
file(READ ${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp _lsan_supp)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lsan_suppressions.inc
     CONTENT "R\"supp(${_lsan_supp})supp\"\n" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp)
target_include_directories(test_arm_renderer PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
