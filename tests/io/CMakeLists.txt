foreach(name csv json number_format text_file output_folder content_hash)
  acrl_add_test(test_${name} SOURCES test_${name}.cc LIBS acrl_io LABELS core)
endforeach()
acrl_add_test(test_script_files SOURCES test_script_files.cc LIBS acrl_signals LABELS core)
