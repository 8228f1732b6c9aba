# The fuzz targets' replay (docs/fuzzing.md): every saved crash in fuzz/regressions/<target>/ and every seed
# of fuzz/targets.txt, through the same functions the libFuzzer targets call (fuzz/fuzz_*.cpp), without
# libFuzzer: in the release build, and under ASan + UBSan in the asan preset (label unit).
set(fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
binnacle_test_suite(binnacle_fuzz_replay_tests LABELS unit fuzz TIMEOUT 300
  SOURCES test_fuzz_replay.cpp
          ${fuzz_dir}/fuzz_nmea.cpp ${fuzz_dir}/fuzz_timestamps.cpp ${fuzz_dir}/fuzz_swing_csv.cpp
          ${fuzz_dir}/fuzz_ship_file.cpp ${fuzz_dir}/fuzz_voyage_file.cpp ${fuzz_dir}/fuzz_corrector_file.cpp
          ${fuzz_dir}/fuzz_adjust_session.cpp ${fuzz_dir}/fuzz_observation_file.cpp
          ${fuzz_dir}/fuzz_analysis_file.cpp ${fuzz_dir}/fuzz_record_import.cpp ${fuzz_dir}/fuzz_workbench.cpp
          ${fuzz_dir}/fuzz_gnss_legs.cpp ${fuzz_dir}/fuzz_current_fit.cpp
          ${PROJECT_SOURCE_DIR}/apps/binnacle/workbench_api.cpp)
target_include_directories(binnacle_fuzz_replay_tests PRIVATE ${fuzz_dir} ${PROJECT_SOURCE_DIR}/apps/binnacle)
target_compile_definitions(binnacle_fuzz_replay_tests PRIVATE
  BINNACLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The program's file keeps its own translation unit (its file-local helpers are the program's).
set_source_files_properties(${PROJECT_SOURCE_DIR}/apps/binnacle/workbench_api.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
