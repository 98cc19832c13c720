# The study application (README command 1 starts it).
add_executable(acrl-studio main.cpp studio.cc studio_options.cc)
target_link_libraries(acrl-studio PRIVATE acrl_ui_main_window acrl_io)
target_compile_definitions(acrl-studio PRIVATE ACRL_VERSION="${PROJECT_VERSION}")

# English, French and German; the .qm files are built in as resources under :/i18n. lupdate
# reads every widget's source for the strings.
file(GLOB_RECURSE acrl_i18n_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.cc
     ${PROJECT_SOURCE_DIR}/app/studio/*.cc)
qt_add_translations(acrl-studio
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/acrl_en.ts ${PROJECT_SOURCE_DIR}/translations/acrl_fr.ts
           ${PROJECT_SOURCE_DIR}/translations/acrl_de.ts
  SOURCES ${acrl_i18n_sources}
  LUPDATE_OPTIONS -no-obsolete -locations none)
