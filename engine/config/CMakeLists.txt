# slip_config: reading YAML settings files with one-line errors (shared by the file loaders).
add_library(slip_config yaml_document.cpp yaml_reader.cpp)
target_link_libraries(slip_config PUBLIC slip_core yaml-cpp slip_options)
