# recto_jobs: the pipeline's steps as jobs on a book — they read the catalogue and masters, run
# the algorithm modules, and record results and paradata.
recto_add_module(jobs
  SOURCES src/reconstruct_job.cpp src/quality_job.cpp
  PUBLIC_DEPS recto::db recto::reconstruct recto::quality
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
if(TARGET recto_restore)
  target_sources(recto_jobs PRIVATE src/restore_job.cpp)
  target_link_libraries(recto_jobs PUBLIC recto::restore)
endif()
