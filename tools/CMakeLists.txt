add_subdirectory(slipsim)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/asset_gen/CMakeLists.txt)
  add_subdirectory(asset_gen)
endif()
