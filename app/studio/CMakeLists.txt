# The study application (README command 1 starts it).
add_executable(acrl-studio main.cpp)
target_link_libraries(acrl-studio PRIVATE acrl_ui_application acrl_resources)
target_compile_definitions(acrl-studio PRIVATE ACRL_VERSION="${PROJECT_VERSION}")
# /usr/bin in the Debian package (cmake/Packaging.cmake)
install(TARGETS acrl-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
