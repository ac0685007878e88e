sightline_test_executable(survey
  SOURCES
    finalize_test.cpp
    id_codec_test.cpp
    journal_test.cpp
    run_survey_test.cpp
    run_view_test.cpp
    survey_files_test.cpp
    survey_plan_test.cpp
    view_record_test.cpp
    view_set_test.cpp
    work_queue_test.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json)
