seahold_test(test_camera_pinhole SOURCES pinhole_test.cpp DEPS seahold::camera)
