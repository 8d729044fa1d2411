seahold_module(sitl
  SOURCES json_backend.cpp channel_map.cpp mavlink.cpp udp_socket.cpp server.cpp
  DEPS seahold::sim seahold::io seahold::geometry seahold::vehicle seahold::core fmt::fmt)
