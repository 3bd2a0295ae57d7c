# The hardware bridge (see README.md): one library per protocol family, slip_hardware on top.
# Never links Bullet, OpenGL or LibTorch (tests/layering checks it).
foreach(part net serial ur robotiq fingertips robot)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
