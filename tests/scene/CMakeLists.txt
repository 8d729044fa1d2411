seahold_test(test_scene_seabed_plane SOURCES seabed_plane_test.cpp DEPS seahold::scene)
seahold_test(test_scene_seabed_texture SOURCES seabed_texture_test.cpp DEPS seahold::scene)
seahold_test(test_scene_renderer SOURCES renderer_test.cpp DEPS seahold::scene ${OpenCV_LIBS})
seahold_test(test_scene_render_scenario SOURCES render_scenario_test.cpp DEPS seahold::scene)
seahold_test(test_scene_cmd_render SOURCES cmd_render_test.cpp ${PROJECT_SOURCE_DIR}/apps/seahold/cmd_render.cpp
             DEPS seahold::scene seahold::io CLI11::CLI11 fmt::fmt ${OpenCV_LIBS})
