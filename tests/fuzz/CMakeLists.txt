# locosim — fuzz targets (docs/testing.md).
#  * LOCOSIM_BUILD_FUZZERS=ON (clang++, scripts/fuzz.sh): <target>_fuzz, libFuzzer binaries.
#  * otherwise, with the tests: <target>_replay, the same entry point driven by
#    replay_main.cpp over the regression inputs and the seeds (ctest fuzz.replay.<target>).
set(LOCOSIM_FUZZ_TARGETS scenario_loader model_loader urdf_loader sweep_loader)

# The seeds each replay also runs: the real files the corpus is built from.
set(fuzz_seeds_scenario_loader ${PROJECT_SOURCE_DIR}/configs)
set(fuzz_seeds_model_loader ${PROJECT_SOURCE_DIR}/models/coco_locomotive.yaml)
set(fuzz_seeds_urdf_loader ${PROJECT_SOURCE_DIR}/models/coco_locomotive.urdf)
set(fuzz_seeds_sweep_loader ${PROJECT_SOURCE_DIR}/configs/sweeps)

foreach(target IN LISTS LOCOSIM_FUZZ_TARGETS)
  if(LOCOSIM_BUILD_FUZZERS)
    set(exe ${target}_fuzz)
    add_executable(${exe} ${target}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe ${target}_replay)
    add_executable(${exe} ${target}_fuzz.cpp replay_main.cpp)
    add_test(NAME fuzz.replay.${target}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${fuzz_seeds_${target}})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS "fuzz;unit" TIMEOUT 120)
  endif()
  target_link_libraries(${exe} PRIVATE locosim_lib)
  target_compile_definitions(${exe} PRIVATE LOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
