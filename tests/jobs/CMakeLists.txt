recto_add_test(jobs_quality_job_test SOURCES quality_job_test.cpp
               DEPS recto::jobs recto::db nlohmann_json::nlohmann_json LABELS jobs TIMEOUT 600)
recto_add_test(jobs_reconstruct_job_test SOURCES reconstruct_job_test.cpp
               DEPS recto::db nlohmann_json::nlohmann_json LABELS jobs TIMEOUT 600)
