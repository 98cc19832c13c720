# The study database: SQLite through QtSql (QtCore + QtSql only, no widgets). The schema and its
# migrations live in schema.cc.
add_library(acrl_store STATIC sqlite_connection.cc schema.cc study_database.cc database_writer.cc
            database_lock.cc consent_form.cc consent_store.cc run_results.cc run_status.cc
            study_export.cc export_folder.cc)
target_link_libraries(acrl_store PUBLIC acrl_options acrl_session acrl_study Qt6::Core Qt6::Sql)
