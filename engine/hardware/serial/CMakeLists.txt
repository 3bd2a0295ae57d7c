# slip_hw_serial: serial ports and pseudo-terminal pairs (POSIX termios).
add_library(slip_hw_serial fd_io.cpp pseudo_terminal.cpp serial_port.cpp)
target_link_libraries(slip_hw_serial PUBLIC slip_core slip_options)
