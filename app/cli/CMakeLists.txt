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

# acrl-cli reference: docs/cli.md, the man pages and the bash completion, from the definitions
# --help shows (acrl-studio's from the list its parser is built from)
target_sources(acrl_cli_commands PRIVATE reference_command.cc reference_model.cc
               reference_markdown.cc reference_man.cc reference_completion.cc)
target_link_libraries(acrl_cli_commands PUBLIC acrl_ui_studio_option_table)

add_executable(acrl-cli main.cpp)
target_link_libraries(acrl-cli PRIVATE acrl_cli_commands)
target_compile_definitions(acrl-cli PRIVATE ACRL_VERSION="${PROJECT_VERSION}")
# /usr/bin in the Debian package (cmake/Packaging.cmake)
install(TARGETS acrl-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The reference, generated into the build tree at the paths the package installs from.
set(ACRL_MAN1_DIR ${CMAKE_BINARY_DIR}/share/man/man1)
set(ACRL_COMPLETION_DIR ${CMAKE_BINARY_DIR}/share/bash-completion/completions)
add_custom_command(
  OUTPUT ${ACRL_MAN1_DIR}/acrl-cli.1 ${ACRL_MAN1_DIR}/acrl-studio.1
         ${ACRL_COMPLETION_DIR}/acrl-cli ${CMAKE_BINARY_DIR}/docs/cli.md
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ACRL_MAN1_DIR} ${ACRL_COMPLETION_DIR}
          ${CMAKE_BINARY_DIR}/docs
  COMMAND acrl-cli reference --format man --program acrl-cli --out ${ACRL_MAN1_DIR}/acrl-cli.1
  COMMAND acrl-cli reference --format man --program acrl-studio
          --out ${ACRL_MAN1_DIR}/acrl-studio.1
  COMMAND acrl-cli reference --format bash-completion --program acrl-cli
          --out ${ACRL_COMPLETION_DIR}/acrl-cli
  COMMAND acrl-cli reference --format markdown --out ${CMAKE_BINARY_DIR}/docs/cli.md
  DEPENDS acrl-cli
  COMMENT "Generating the command-line reference (man pages, bash completion, docs/cli.md)"
  VERBATIM)
add_custom_target(cli_reference ALL
                  DEPENDS ${ACRL_MAN1_DIR}/acrl-cli.1 ${ACRL_MAN1_DIR}/acrl-studio.1
                          ${ACRL_COMPLETION_DIR}/acrl-cli ${CMAKE_BINARY_DIR}/docs/cli.md)
