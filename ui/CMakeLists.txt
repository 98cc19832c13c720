# Qt Widgets of the study application. Widgets show state and forward user actions.
set(CMAKE_AUTOMOC ON)

add_library(acrl_ui_arm_view STATIC
  arm_view/arm_overlay.cc arm_view/arm_view_worker.cc arm_view/arm_view.cc)
target_link_libraries(acrl_ui_arm_view PUBLIC acrl_options acrl_render Qt6::Widgets)
