# The paper's analyses (its Figures 1-6 and the within-participant statistics), computed from a
# study database or a batch folder. Plain C++ apart from acrl_store, which reads the database.
add_library(acrl_analysis STATIC study_data.cc study_loader.cc figure_data.cc study_statistics.cc
            report_files.cc feedback_correlation.cc reaction_delay.cc participant_fit.cc)
target_link_libraries(acrl_analysis PUBLIC acrl_options acrl_study acrl_stats acrl_batch acrl_store
                      acrl_io)
