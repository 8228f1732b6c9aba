# Google Benchmark programs (see docs/performance.md).
find_package(benchmark REQUIRED)

add_executable(binnacle_bench bench_model.cpp bench_single_course.cpp bench_nmea.cpp bench_monitor.cpp)
target_link_libraries(binnacle_bench PRIVATE binnacle benchmark::benchmark_main binnacle_warnings)

# The NMEA benchmark's mixed log, written to a file for bench/pynmea2_parse.py (bench/nmea_vs_pynmea2):
# the same source file as the benchmark, so both parsers read the very same lines.
add_executable(binnacle_nmea_log bench_nmea.cpp)
target_compile_definitions(binnacle_nmea_log PRIVATE BINNACLE_NMEA_LOG_WRITER)
target_link_libraries(binnacle_nmea_log PRIVATE binnacle binnacle_warnings)
