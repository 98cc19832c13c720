# Tests of the EMG pipeline and recordings ("core"), and of acrl-cli emg / batch --emg ("cli").
foreach(name high_pass_filter moving_window emg_calibration emg_calibrator emg_pipeline
        recorded_emg_control raw_emg_file myo_readings_file emg_recordings)
  acrl_add_test(test_${name} SOURCES test_${name}.cc LIBS acrl_emg LABELS core)
endforeach()
acrl_add_test(test_cli_emg SOURCES test_cli_emg.cc LIBS acrl_emg LABELS cli)
if(TARGET test_cli_emg)
  add_dependencies(test_cli_emg acrl-cli)
endif()
# no reader's memory grows with a number in its input (every text reader of the application)
acrl_add_test(test_reader_memory SOURCES test_reader_memory.cc LIBS acrl_emg acrl_study LABELS core)
