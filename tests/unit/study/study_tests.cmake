# Unit tests of tools/study (owned by the study helper). Included from
# tests/unit/CMakeLists.txt; builds only when shoal-study is configured.
if(TARGET shoal_study_core)
  shoal_unit_test(shoal_study_tests
    SOURCES
      study/aggregate_test.cpp
      study/run_row_test.cpp
      study/progress_test.cpp
      study/run_outcome_test.cpp
      study/report_document_test.cpp
      study/layout_families_test.cpp
      study/generalize_report_test.cpp
      study/calibration_space_test.cpp
      study/calibration_objective_test.cpp
      study/calibration_log_test.cpp
      study/calibration_search_test.cpp
    LIBS shoal_study_core yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
endif()
