# Qt Widgets of the study application. Widgets show state and forward user actions.
set(CMAKE_AUTOMOC ON)

# text over arm-view frames: QtGui only, so the command-line tool needs no widgets
add_library(acrl_ui_arm_overlay STATIC arm_view/arm_overlay.cc)
target_link_libraries(acrl_ui_arm_overlay PUBLIC acrl_options Qt6::Gui)

add_library(acrl_ui_arm_view STATIC arm_view/arm_view_worker.cc arm_view/arm_view.cc)
target_link_libraries(acrl_ui_arm_view PUBLIC acrl_ui_arm_overlay acrl_render Qt6::Widgets)

# the experimenter's live plots: angle, EMG and reward over the last target window
add_library(acrl_ui_live_plots STATIC live_plots.cc)
target_link_libraries(acrl_ui_live_plots PUBLIC acrl_options acrl_session Qt6::Widgets
                      QCustomPlotQt6::QCustomPlotQt6)
