# The headless command-line tool: thin wiring over core/.
# Every subcommand runs through subcommand.cc: parsing, --help, usage errors and exit codes.
add_library(acrl_cli_commands STATIC arguments.cc subcommand.cc commands.cc progress_bar.cc
            batch_command.cc render_command.cc emg_command.cc myo_command.cc export_command.cc
            report_command.cc demo_command.cc fit_command.cc qt_application.cc
            parameter_options.cc sweep_command.cc sweep_slurm_command.cc slurm_job.cc)
target_link_libraries(acrl_cli_commands PUBLIC acrl_options acrl_batch acrl_render
                      acrl_ui_arm_overlay)
target_compile_definitions(acrl_cli_commands PRIVATE ACRL_VERSION="${PROJECT_VERSION}")
# acrl-cli emg
target_link_libraries(acrl_cli_commands PUBLIC acrl_emg)
# acrl-cli myo
target_link_libraries(acrl_cli_commands PUBLIC acrl_device_myo acrl_emg)
# acrl-cli report
target_link_libraries(acrl_cli_commands PUBLIC acrl_analysis acrl_ui_figures)
# acrl-cli sweep
target_link_libraries(acrl_cli_commands PUBLIC acrl_sweep acrl_ui_figures)
# acrl-cli export
target_link_libraries(acrl_cli_commands PUBLIC acrl_store)
# acrl-cli fit-participant
target_link_libraries(acrl_cli_commands PUBLIC acrl_analysis acrl_human)
# acrl-cli power
target_sources(acrl_cli_commands PRIVATE power_command.cc power_output.cc)
target_link_libraries(acrl_cli_commands PUBLIC acrl_power acrl_ui_power_figure)

add_executable(acrl-cli main.cpp)
target_link_libraries(acrl-cli PRIVATE acrl_cli_commands)
target_compile_definitions(acrl-cli PRIVATE ACRL_VERSION="${PROJECT_VERSION}")
# /usr/bin in the Debian package (cmake/Packaging.cmake)
install(TARGETS acrl-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
