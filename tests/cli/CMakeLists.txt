acrl_add_test(test_cli_batch SOURCES test_cli_batch.cc LIBS acrl_io LABELS cli)
add_dependencies(test_cli_batch acrl-cli)
acrl_add_test(test_cli_render SOURCES test_cli_render.cc LABELS cli)
add_dependencies(test_cli_render acrl-cli)
acrl_add_test(test_cli_export SOURCES test_cli_export.cc LIBS acrl_store acrl_io LABELS cli)
add_dependencies(test_cli_export acrl-cli)
acrl_add_test(test_cli_report SOURCES test_cli_report.cc LIBS acrl_store acrl_io Qt6::Gui LABELS cli)
add_dependencies(test_cli_report acrl-cli)
acrl_add_test(test_cli_demo SOURCES test_cli_demo.cc LIBS acrl_store acrl_io LABELS cli)
add_dependencies(test_cli_demo acrl-cli)
# the paper's findings in a 13-participant paper2017 demo study's report (per_run.csv)
acrl_add_test(test_paper_findings SOURCES test_paper_findings.cc LIBS acrl_io LABELS cli)
add_dependencies(test_paper_findings acrl-cli)
# every command that opens a study database, against foreign, read-only and busy files
acrl_add_test(test_cli_database_files SOURCES test_cli_database_files.cc
              LIBS acrl_store acrl_io acrl_ui_application LABELS cli)
target_compile_definitions(test_cli_database_files PRIVATE
                           ACRL_STUDIO_PATH="$<$<TARGET_EXISTS:acrl-studio>:$<TARGET_FILE:acrl-studio>>")
add_dependencies(test_cli_database_files acrl-cli)
if(TARGET acrl-studio)
  add_dependencies(test_cli_database_files acrl-studio)
endif()
acrl_add_test(test_cli_full_disk SOURCES test_cli_full_disk.cc LIBS acrl_store acrl_io Qt6::Core LABELS cli)
add_dependencies(test_cli_full_disk acrl-cli acrl_full_disk)
# --help and usage errors of every subcommand, from the command list acrl-cli dispatches on
acrl_add_test(test_cli_subcommands SOURCES test_cli_subcommands.cc LIBS acrl_cli_commands LABELS cli)
add_dependencies(test_cli_subcommands acrl-cli)
# the task variants (trajectory, feedbackBudget) through batch, report, render, a session, a study
acrl_add_test(test_cli_variants SOURCES test_cli_variants.cc
              LIBS acrl_session acrl_store acrl_study acrl_io LABELS cli)
add_dependencies(test_cli_variants acrl-cli)
acrl_add_test(test_cli_fit SOURCES test_cli_fit.cc LIBS acrl_analysis acrl_human acrl_io LABELS cli)
add_dependencies(test_cli_fit acrl-cli)
# acrl-cli sweep plan, run, status and collect: runs equal batch's, shared, resumed, collected
acrl_add_test(test_cli_sweep SOURCES test_cli_sweep.cc LIBS acrl_io LABELS cli)
add_dependencies(test_cli_sweep acrl-cli)
# acrl-cli power: its files, the report's own test on the same study, a seed, the null check
acrl_add_test(test_cli_power SOURCES test_cli_power.cc LIBS acrl_io LABELS cli)
add_dependencies(test_cli_power acrl-cli)
# acrl-cli reference: --help is each definition's text, and the reference lists every option
acrl_add_test(test_cli_reference SOURCES test_cli_reference.cc LIBS acrl_cli_commands LABELS cli)
target_compile_definitions(test_cli_reference PRIVATE
                           ACRL_STUDIO_PATH="$<$<TARGET_EXISTS:acrl-studio>:$<TARGET_FILE:acrl-studio>>")
add_dependencies(test_cli_reference acrl-cli)
if(TARGET acrl-studio)
  add_dependencies(test_cli_reference acrl-studio)
endif()
# acrl-cli export's notes.csv and calibrations.csv
acrl_add_test(test_cli_export_notes SOURCES test_cli_export_notes.cc LIBS acrl_store acrl_io
              LABELS cli)
add_dependencies(test_cli_export_notes acrl-cli)
