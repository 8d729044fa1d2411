seahold_module(experiments
  SOURCES sweep.cpp sweep_files.cpp sweep_merge.cpp ch3.cpp ch5.cpp ch6.cpp ch7.cpp faults.cpp faults_loop.cpp
          ch5/sequence.cpp ch5/interframe.cpp ch5/window_size.cpp ch5/static_consistency.cpp
          ch5/illumination.cpp ch5/timing.cpp
          study.cpp currents.cpp bluerov2.cpp tracker_study.cpp tracker_study/photo_sequence.cpp tracker_study/pipelines.cpp
          tracker_study/rendered_sequence.cpp
  DEPS seahold::sim seahold::io seahold::rig seahold::scene seahold::tracking TBB::tbb fmt::fmt
       nlohmann_json::nlohmann_json)
