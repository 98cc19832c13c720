acrl_add_test(test_cli_batch SOURCES test_cli_batch.cc LIBS acrl_io LABELS cli)
add_dependencies(test_cli_batch acrl-cli)
acrl_add_test(test_cli_render SOURCES test_cli_render.cc LABELS cli)
add_dependencies(test_cli_render acrl-cli)
