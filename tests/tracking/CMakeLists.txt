# SEAHOLD_TESTDATA_DIR: where scripts/fetch_test_data.sh put the real sequences (default
# build/testdata); tests that need them skip with a message when they are absent. The
# environment variable of the same name overrides it at run time.
set(SEAHOLD_TESTDATA_DIR "${PROJECT_SOURCE_DIR}/build/testdata" CACHE PATH "Real test sequences (scripts/fetch_test_data.sh)")
set(tracking_test_defs SEAHOLD_TESTDATA_DIR="${SEAHOLD_TESTDATA_DIR}")
seahold_test(test_tracking_selection SOURCES selection_test.cpp DEPS seahold::tracking)
seahold_test(test_tracking_patch SOURCES patch_test.cpp DEPS seahold::tracking)
seahold_test(test_tracking_klt SOURCES klt_test.cpp DEPS seahold::tracking)
seahold_test(test_tracking_x84 SOURCES x84_test.cpp DEPS seahold::tracking)
seahold_test(test_tracking_consistency SOURCES consistency_test.cpp DEPS seahold::tracking)
seahold_test(test_tracking_feature SOURCES feature_test.cpp DEPS seahold::tracking)
seahold_test(test_tracking_tracker SOURCES tracker_test.cpp DEPS seahold::tracking seahold::geometry)
seahold_test(test_tracking_reference SOURCES reference_test.cpp DEPS seahold::tracking seahold::geometry ${OpenCV_LIBS})
seahold_test(test_tracking_reacquire SOURCES reacquire_test.cpp DEPS seahold::tracking seahold::geometry ${OpenCV_LIBS})
seahold_test(test_tracking_relocaliser SOURCES relocaliser_test.cpp DEPS seahold::tracking)
foreach(t test_tracking_selection test_tracking_patch test_tracking_klt test_tracking_x84
          test_tracking_consistency test_tracking_feature test_tracking_tracker test_tracking_reference
          test_tracking_reacquire test_tracking_relocaliser)
  target_compile_definitions(${t} PRIVATE ${tracking_test_defs})
endforeach()
