# EMG pipeline and recordings: plain C++ (no Qt). The pipeline's stages, its calibration, the
# streaming pipeline, the replay and replayed control source, and the recording file formats.
add_library(acrl_emg STATIC
            high_pass_filter.cc moving_window.cc emg_calibration.cc emg_pipeline.cc
            emg_calibrator.cc emg_replay.cc recorded_emg_control.cc
            emg_text_parser.cc raw_emg_file.cc myo_readings_file.cc emg_recording_reader.cc)
target_link_libraries(acrl_emg PUBLIC acrl_options acrl_io acrl_signals acrl_stats
                      acrl_device_protocol)
