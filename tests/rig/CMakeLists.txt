set(rig_test_defs SEAHOLD_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
seahold_test(test_rig_stepper_axis SOURCES stepper_axis_test.cpp DEPS seahold::rig)
seahold_test(test_rig_emulation SOURCES emulation_test.cpp DEPS seahold::rig)
seahold_test(test_rig_file SOURCES rig_file_test.cpp DEPS seahold::rig)
# The chapter 3 experiment is compiled in directly (it belongs to seahold::experiments).
seahold_test(test_rig_ch3 SOURCES ch3_test.cpp ${PROJECT_SOURCE_DIR}/src/seahold/experiments/ch3.cpp
             DEPS seahold::rig seahold::io fmt::fmt)
foreach(t test_rig_stepper_axis test_rig_emulation test_rig_file test_rig_ch3)
  target_compile_definitions(${t} PRIVATE ${rig_test_defs})
endforeach()
