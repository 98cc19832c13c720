# The live session: the runner thread, the press queue and the session log. Plain C++17 and
# std::thread; the GUI and the database writer read the log.
add_library(acrl_session STATIC press_queue.cc session_log.cc session_feedback.cc session_runner.cc
            live_metrics.cc live_control.cc agent_intent.cc)
target_link_libraries(acrl_session PUBLIC acrl_options acrl_study acrl_stats Threads::Threads)
