# slip_hw_fingertips: the Robotiq TSF-85 fingertips' USB packet protocol, its link and its server.
add_library(slip_hw_fingertips fingertip_link.cpp fingertip_protocol.cpp fingertip_stream_server.cpp)
target_link_libraries(slip_hw_fingertips PUBLIC slip_hw_serial slip_core slip_options Threads::Threads)
