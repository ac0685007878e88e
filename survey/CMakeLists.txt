# survey/ — visibility surveys of many views: view sets (sphere, camera file, cells of sample
# points), the per-view work, records and the journal, the work queue and worker threads, the
# reductions (per-face counts, sampled PVS) and their files. A user of the public API; no MPI here
# (the transport is the command's, app/survey_mpi.cpp).
sightline_layer(survey
  SOURCES
    finalize.cpp
    id_codec.cpp
    journal.cpp
    run_survey.cpp
    run_view.cpp
    survey_dir.cpp
    survey_files.cpp
    survey_plan.cpp
    view_record.cpp
    view_set.cpp
    work_queue.cpp
    worker_pool.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
