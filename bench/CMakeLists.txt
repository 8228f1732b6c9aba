# Google Benchmark programs (see docs/performance.md).
find_package(benchmark REQUIRED)

add_executable(binnacle_bench bench_model.cpp bench_single_course.cpp)
target_link_libraries(binnacle_bench PRIVATE binnacle benchmark::benchmark_main binnacle_warnings)
