# slip_hw_net: TCP client and listener helpers for every hardware link and server (POSIX sockets).
add_library(slip_hw_net tcp_stream.cpp tcp_listener.cpp)
target_link_libraries(slip_hw_net PUBLIC slip_core PRIVATE slip_options)
