# The study application (README command 1 starts it).
add_executable(acrl-studio main.cpp studio.cc studio_options.cc)
target_link_libraries(acrl-studio PRIVATE acrl_ui_main_window acrl_ui_study acrl_ui_review acrl_ui_i18n acrl_resources acrl_io)
target_compile_definitions(acrl-studio PRIVATE ACRL_VERSION="${PROJECT_VERSION}")
