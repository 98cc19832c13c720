# Qt Test suites for the widgets, run on the offscreen platform.
set(CMAKE_AUTOMOC ON)

function(acrl_add_qt_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE acrl_options ${ARGN} Qt6::Test)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endfunction()

acrl_add_qt_test(test_arm_view acrl_ui_arm_view)
acrl_add_qt_test(test_live_plots acrl_ui_live_plots)
acrl_add_qt_test(test_main_window acrl_ui_main_window)
target_compile_definitions(test_main_window PRIVATE ACRL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")
acrl_add_qt_test(test_translations acrl_ui_i18n acrl_ui_feedback_pad)
acrl_add_qt_test(test_study_runner acrl_ui_study acrl_resources)
acrl_add_qt_test(test_review_window acrl_ui_review)
target_include_directories(test_review_window PRIVATE ${PROJECT_SOURCE_DIR})
