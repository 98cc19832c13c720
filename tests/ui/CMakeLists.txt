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
acrl_add_qt_test(test_study_runner acrl_ui_study acrl_ui_i18n acrl_resources)
target_compile_definitions(test_study_runner PRIVATE ACRL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")
acrl_add_qt_test(test_review_window acrl_ui_review acrl_ui_i18n)
target_include_directories(test_review_window PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_review_window PRIVATE ACRL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")
acrl_add_qt_test(test_studio_application acrl_ui_application acrl_resources)
# every study figure at the review's, the large dialog's and the report's sizes, in en, fr, de
acrl_add_qt_test(test_figures_fit acrl_ui_figures acrl_ui_i18n acrl_cli_commands)
# every figure in three languages at five sizes: over two minutes under the sanitizers
set_tests_properties(test_figures_fit PROPERTIES TIMEOUT 360)

# --help and --version with no display at all (no DISPLAY, no platform plugin chosen): they
# print and exit 0
foreach(flag help version)
  add_test(NAME studio_${flag}_without_display
           COMMAND sh -c "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM \"$1\" --${flag} && echo EXIT-0"
                   sh $<TARGET_FILE:acrl-studio>)
endforeach()
set_tests_properties(studio_help_without_display PROPERTIES LABELS ui
                     PASS_REGULAR_EXPRESSION "--review.*--database.*Exit status: 0.*3 steps of a run.*EXIT-0")
# --language applies to --help too
add_test(NAME studio_help_in_french_without_display
         COMMAND sh -c "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM \"$1\" --language fr --help && echo EXIT-0"
                 sh $<TARGET_FILE:acrl-studio>)
set_tests_properties(studio_help_in_french_without_display PROPERTIES LABELS ui
                     PASS_REGULAR_EXPRESSION "Code de sortie.*EXIT-0")
set_tests_properties(studio_version_without_display PROPERTIES LABELS ui
                     PASS_REGULAR_EXPRESSION "acrl-studio 0\\.1\\.0.*EXIT-0")
acrl_add_qt_test(test_preferences acrl_ui_preferences acrl_ui_main_window acrl_ui_application)
# the EMG source panel against the mock armband (tests/device/mock_armband.h)
acrl_add_qt_test(test_emg_source_panel acrl_ui_emg_source)
target_compile_definitions(test_emg_source_panel PRIVATE ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_tests_properties(test_emg_source_panel PROPERTIES LABELS "ui;device" TIMEOUT 240)
acrl_add_qt_test(test_main_window_status acrl_ui_main_window)
target_compile_definitions(test_main_window_status PRIVATE ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_tests_properties(test_main_window_status PROPERTIES LABELS "ui;device" TIMEOUT 180)
# the studio's live defaults run the Simbody arm; each run records its arm, and review shows it
acrl_add_qt_test(test_live_arm acrl_ui_main_window acrl_ui_review)
# one whole participant through the real application, with the mock armband, and the faults
# that used to ruin a session replayed
acrl_add_qt_test(test_walkthrough acrl_ui_application acrl_resources)
target_compile_definitions(test_walkthrough PRIVATE ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ACRL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")
set_tests_properties(test_walkthrough PROPERTIES LABELS "ui;device;walkthrough" TIMEOUT 300)
# the same participant in French and in German (the faults are language-blind)
foreach(language fr de)
  add_test(NAME test_walkthrough_${language} COMMAND test_walkthrough aWholeParticipant)
  set_tests_properties(test_walkthrough_${language} PROPERTIES LABELS "ui;device;walkthrough" TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ACRL_WALKTHROUGH_LANGUAGE=${language}")
endforeach()
# the live session under faults through the application: a full disk at quit (the fault layer
# preloaded; the test fills and frees the disk itself), --quit-after on a full disk and kill -9
# (acrl-studio as a child), and a stalled link of the mock armband
acrl_add_qt_test(test_live_faults acrl_ui_application acrl_resources)
target_compile_definitions(test_live_faults PRIVATE ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ACRL_STUDIO_BIN="$<TARGET_FILE:acrl-studio>"
                           ACRL_FULL_DISK_LIB="${CMAKE_BINARY_DIR}/tests/$<TARGET_FILE_NAME:acrl_full_disk>")
add_dependencies(test_live_faults acrl-studio acrl_full_disk)
set_tests_properties(test_live_faults PROPERTIES LABELS "ui;device;faults" TIMEOUT 240
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LD_PRELOAD=${CMAKE_BINARY_DIR}/tests/$<TARGET_FILE_NAME:acrl_full_disk>")
# what the participant sees (display channel D) and the live feedback budget
acrl_add_qt_test(test_participant_display acrl_ui_main_window acrl_ui_review acrl_ui_study)
# the live metrics' last window is one cycle of the run's trajectory
acrl_add_qt_test(test_session_controller acrl_ui_session)
# the study runner's pilot: simulated participants of a population, then the simulated conditions
acrl_add_qt_test(test_simulated_pilot acrl_ui_study acrl_resources)
target_compile_definitions(test_simulated_pilot PRIVATE ACRL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")
# every language fits the main, participant, runner and review windows at their sizes; the
# screenshots of docs/ in French, German and a dark palette (written to the build tree's tests/)
acrl_add_qt_test(test_windows_fit acrl_ui_study acrl_ui_review acrl_ui_widget_fit acrl_ui_theme
                 acrl_ui_i18n acrl_resources)
target_compile_definitions(test_windows_fit PRIVATE ACRL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")
set_tests_properties(test_windows_fit PROPERTIES LABELS "ui;docs" TIMEOUT 240)
# every control has an accessible name (and a description where it needs one); the session runs
# from the keyboard
acrl_add_qt_test(test_accessibility acrl_ui_study acrl_ui_review acrl_resources)
target_include_directories(test_accessibility PRIVATE ${PROJECT_SOURCE_DIR})
# the experimenter's note during a run, and the notes in the review's replay
acrl_add_qt_test(test_session_notes acrl_ui_main_window)
acrl_add_qt_test(test_replay_notes acrl_ui_review)

# The images of docs/ that these suites write (docs/screenshots.txt, "build:"): the docs test
# docs_screenshots checks that each is still made, at its size (label docs; the suites run
# first, as its fixture's set-up). test_figures_fit keeps its grids in tests/figures for it.
if(NOT ACRL_SANITIZE AND NOT ACRL_SANITIZE_THREAD)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/tests/figures)
  set_tests_properties(test_figures_fit PROPERTIES ENVIRONMENT
                       "QT_QPA_PLATFORM=offscreen;ACRL_FIGURES_DIR=${CMAKE_BINARY_DIR}/tests/figures")
  set_tests_properties(test_main_window test_study_runner test_walkthrough test_review_window
                       test_figures_fit test_windows_fit PROPERTIES FIXTURES_SETUP docs_screenshots)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME docs_screenshots
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/check_screenshots.py
                   ${PROJECT_SOURCE_DIR}/docs/screenshots.txt ${PROJECT_SOURCE_DIR}/docs build
                   ${CMAKE_BINARY_DIR})
  set_tests_properties(docs_screenshots PROPERTIES LABELS docs FIXTURES_REQUIRED docs_screenshots)
endif()
