# Tests of engine/hardware, one folder per protocol family (as the sources).
foreach(part net serial ur robotiq fingertips robot)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
