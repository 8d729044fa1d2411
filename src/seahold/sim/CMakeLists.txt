seahold_module(sim
  SOURCES outcome.cpp point_sensor.cpp image_sensor.cpp controller.cpp plant.cpp
          laws/law_registry.cpp laws/two_half_d.cpp laws/two_half_d_full.cpp laws/cog_2d.cpp laws/image_based.cpp
          laws/ground_truth_pid.cpp laws/two_half_d_6dof.cpp
          attitude_hold.cpp camera_video.cpp fault_schedule.cpp period_profile.cpp sensor.cpp timeseries.cpp hold_policy.cpp station_displacement.cpp mcap_log.cpp run.cpp
  DEPS seahold::io seahold::vehicle seahold::rig seahold::geometry seahold::servo seahold::scene seahold::tracking
       seahold::camera fmt::fmt nlohmann_json::nlohmann_json ${OpenCV_LIBS})
