# locosim — benchmarks (Google Benchmark). Run: build/bench/locosim_bench
find_package(benchmark REQUIRED)
add_executable(locosim_bench
  compare_bench.cpp
  polach_bench.cpp
  scenario_bench.cpp
  cost_model_bench.cpp
  realization_bench.cpp
  wheelset_contact_bench.cpp
)
target_link_libraries(locosim_bench PRIVATE locosim_lib benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(locosim_bench PRIVATE LOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
