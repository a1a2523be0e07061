find_package(GTest REQUIRED)
include(GoogleTest)
set(FCV_TESTS test_contacts_io test_degenerate test_agreement test_lp test_naive test_harness test_findints test_peers test_regressions
    test_complete test_fuzz_spatial test_nsc_filter test_angle test_findints_paths test_exact_tier test_exact_geometry
    test_toy_method test_external_plugin test_ponce test_ponce_regions test_shards)
foreach(t ${FCV_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE fcv_harness GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE FCV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
target_compile_definitions(test_external_plugin PRIVATE FCV_NAIVE_PLUGIN="$<TARGET_FILE:fcv_naive_plugin>")
add_dependencies(test_external_plugin fcv_naive_plugin)
add_test(NAME pytest COMMAND ${FCV_PYTHON} -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/python
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# COST: the longest test starts first under ctest -j (a fresh build directory has no timings to order by)
set_tests_properties(pytest PROPERTIES ENVIRONMENT "FCV_BIN=$<TARGET_FILE:fcv>;FCV_PYTHONPATH=${CMAKE_BINARY_DIR}/python" TIMEOUT 1200 COST 100000)
# The benchmark must keep running (its numbers are printed, never asserted).
add_test(NAME bench_smoke COMMAND fcv_bench_exact ${CMAKE_SOURCE_DIR}/corpus/2d/star.contacts --reps 1 --gmp-quads 2000)
add_test(NAME bench_findints_smoke COMMAND fcv_bench_findints --reps 1 --objects star)
add_test(NAME bench_complete_smoke COMMAND fcv_bench_complete --grasps 120)
add_test(NAME bench_nsc_smoke COMMAND fcv_bench_nsc --grasps 50 --reps 1)
# A bounded differential campaign: fcv fuzz exits 1 if two exact paths ever disagree.
add_test(NAME fuzz_smoke COMMAND fcv fuzz --count 128 --seed 7 --quiet)
add_test(NAME fuzz_seconds_smoke COMMAND fcv fuzz --seconds 10 --seed 11 --quiet)
set_tests_properties(fuzz_smoke fuzz_seconds_smoke PROPERTIES TIMEOUT 120)
# -ffp-contract=off everywhere: no object file of float/, algo/, model/ or peers/ but naive_fma's holds an FMA instruction.
add_test(NAME no_fma_outside_naive_fma
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_no_fma.sh $<TARGET_OBJECTS:fcv_float> $<TARGET_OBJECTS:fcv_algo>
                 $<TARGET_OBJECTS:fcv_model> $<TARGET_OBJECTS:fcv_peers>)
