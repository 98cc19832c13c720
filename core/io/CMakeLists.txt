add_library(acrl_io STATIC number_format.cc content_hash.cc json.cc csv.cc text_file.cc
            atomic_file_writer.cc output_folder.cc text_buffer.cc)
target_link_libraries(acrl_io PUBLIC acrl_options)
