foreach(name json_backend channel_map mavlink server)
  seahold_test(test_sitl_${name} SOURCES ${name}_test.cpp DEPS seahold::sitl nlohmann_json::nlohmann_json)
endforeach()
