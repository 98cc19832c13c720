# Qt Widgets of the study application. Widgets show state and forward user actions.
set(CMAKE_AUTOMOC ON)

# text over arm-view frames: QtGui only, so the command-line tool needs no widgets
add_library(acrl_ui_arm_overlay STATIC arm_view/arm_overlay.cc)
target_link_libraries(acrl_ui_arm_overlay PUBLIC acrl_options Qt6::Gui)

add_library(acrl_ui_arm_view STATIC arm_view/arm_view_worker.cc arm_view/arm_view.cc
            arm_view/intent_arc.cc)
target_link_libraries(acrl_ui_arm_view PUBLIC acrl_ui_arm_overlay acrl_render Qt6::Widgets)

add_library(acrl_ui_feedback_pad STATIC feedback_pad/feedback_pad.cc)
target_link_libraries(acrl_ui_feedback_pad PUBLIC acrl_options acrl_ui_theme Qt6::Widgets)

add_library(acrl_ui_session STATIC session/session_controller.cc)
target_link_libraries(acrl_ui_session PUBLIC acrl_options acrl_session acrl_store Qt6::Core)

# the look of the QCustomPlot axes, shared by the live plots and the study figures
add_library(acrl_ui_plot_style STATIC plot_style/axis_style.cc)
target_link_libraries(acrl_ui_plot_style PUBLIC acrl_options Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6)

# the experimenter's live plots: angle, EMG and reward over the last target window
add_library(acrl_ui_live_plots STATIC live_plots/live_plots.cc)
target_link_libraries(acrl_ui_live_plots PUBLIC acrl_options acrl_session acrl_ui_plot_style Qt6::Widgets
                      QCustomPlotQt6::QCustomPlotQt6)

# the participant's control signal: simulated, a recording, or the Myo with its calibration
add_library(acrl_ui_emg_source STATIC emg_source/emg_source_panel.cc emg_source/myo_error_text.cc)
target_link_libraries(acrl_ui_emg_source PUBLIC acrl_ui_theme acrl_ui_session acrl_emg acrl_device_myo Qt6::Widgets)

# Preferences: the feedback keys' rule, the one-key capture field, and the settings, which store
# only what the user chose
add_library(acrl_ui_preferences STATIC preferences/feedback_keys.cc preferences/key_capture_edit.cc
            preferences/studio_settings.cc preferences/preferences_dialog.cc)
target_link_libraries(acrl_ui_preferences PUBLIC acrl_options acrl_ui_theme acrl_ui_feedback_pad Qt6::Widgets)

# the experimenter's and the participant's windows, and the About dialog
add_library(acrl_ui_main_window STATIC main_window/main_window.cc main_window/participant_window.cc
            about/about_dialog.cc)
target_link_libraries(acrl_ui_main_window PUBLIC acrl_ui_arm_view acrl_ui_feedback_pad acrl_ui_session
                      acrl_ui_live_plots acrl_ui_emg_source Qt6::Widgets)
target_link_libraries(acrl_ui_main_window PUBLIC acrl_ui_preferences acrl_ui_theme)
# the experimenter's note on the live run
target_sources(acrl_ui_main_window PRIVATE main_window/note_bar.cc)

# English, French and German; the .qm files are built in as resources under :/i18n. lupdate
# reads every widget's and the application's sources for the strings.
add_library(acrl_ui_i18n STATIC i18n/translations.cc)
target_link_libraries(acrl_ui_i18n PUBLIC acrl_options Qt6::Core)
file(GLOB_RECURSE acrl_i18n_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.cc
     ${PROJECT_SOURCE_DIR}/ui/*.h ${PROJECT_SOURCE_DIR}/app/studio/*.cc ${PROJECT_SOURCE_DIR}/app/studio/*.h)
qt_add_translations(acrl_ui_i18n
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/acrl_en.ts ${PROJECT_SOURCE_DIR}/translations/acrl_fr.ts
           ${PROJECT_SOURCE_DIR}/translations/acrl_de.ts
  SOURCES ${acrl_i18n_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none)

# the study runner: studies, participants, consent, the conditions in order, withdrawal
add_library(acrl_ui_study STATIC study/consent_dialog.cc study/study_runner.cc study/runner_page.cc
            study/study_labels.cc study/study_page.cc study/new_study_dialog.cc
            study/participant_page.cc study/consent_page.cc study/armband_page.cc
            study/practice_page.cc study/part_page.cc study/comments_page.cc study/done_page.cc
            study/simulated_runs.cc)
target_link_libraries(acrl_ui_study PUBLIC acrl_ui_theme acrl_ui_main_window acrl_store Qt6::Widgets Qt6::Concurrent)

# the paper's Figures 1-6 as QCustomPlot figures fitted to their size, their one list, their
# PNG/PDF/SVG export, the card that shows one in a window, and the check of their layout: the
# report (acrl-cli report) draws them offscreen, the review window on screen
find_package(Qt6 REQUIRED COMPONENTS Svg)
add_library(acrl_ui_figures STATIC figures/figure_style.cc figures/study_figures.cc
            figures/figure_export.cc figures/figure_list.cc figures/figure_card.cc
            figures/figure_layout.cc)
target_link_libraries(acrl_ui_figures PUBLIC acrl_options acrl_analysis acrl_ui_plot_style
                      Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
target_sources(acrl_ui_figures PRIVATE figures/sweep_figures.cc)  # acrl-cli sweep collect's
target_link_libraries(acrl_ui_figures PUBLIC acrl_sweep)
# the power curve of acrl-cli power, in the study figures' look
add_library(acrl_ui_power_figure STATIC figures/power_figure.cc)
target_link_libraries(acrl_ui_power_figure PUBLIC acrl_ui_figures acrl_power)

# offline review of a study database, in three panes: the run browser, the replay of one run,
# and the analyses (read in the background)
add_library(acrl_ui_review STATIC review/review_window.cc review/review_timing.cc
            review/run_browser.cc review/replay_pane.cc review/timeline_slider.cc
            review/analyses_pane.cc review/review_loader.cc)
target_link_libraries(acrl_ui_review PUBLIC acrl_ui_theme acrl_ui_arm_view acrl_ui_live_plots acrl_ui_figures
                      acrl_ui_preferences acrl_store acrl_analysis Qt6::Widgets Qt6::Concurrent)

# acrl-studio's options, defined once: its parser and acrl-cli reference read them (QtCore only)
add_library(acrl_ui_studio_option_table STATIC application/studio_option_table.cc)
target_link_libraries(acrl_ui_studio_option_table PUBLIC acrl_options Qt6::Core)
# the application object: owns the stores and every window, and decides what closing one means
add_library(acrl_ui_application STATIC application/studio_application.cc application/studio_options.cc)
target_link_libraries(acrl_ui_application PUBLIC acrl_ui_studio_option_table)
target_link_libraries(acrl_ui_application PUBLIC acrl_ui_main_window acrl_ui_study acrl_ui_review acrl_ui_i18n
                      acrl_io acrl_study Qt6::Widgets)

# the palette's meaningful colours, readable in a light and a dark theme
add_library(acrl_ui_theme STATIC theme/theme_colours.cc)
target_link_libraries(acrl_ui_theme PUBLIC acrl_options Qt6::Gui)

# the check that no text of a window is cut, in any language (the windows' fit test's)
add_library(acrl_ui_widget_fit STATIC widget_fit/widget_fit.cc)
target_link_libraries(acrl_ui_widget_fit PUBLIC acrl_options acrl_ui_figures Qt6::Widgets)
