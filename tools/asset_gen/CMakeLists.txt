# slip_asset_gen: regenerates the project-made assets under assets/ (see assets/README.md).
# The library holds everything but main() so the tests can generate in memory.
add_library(slip_asset_gen_lib STATIC
  asset_catalog.cpp
  asset_files.cpp
  sidecar_writer.cpp
  gripper_asset.cpp
  extrusion_mesh.cpp
  lathe_mesh.cpp
  number_format.cpp
  obj_writer.cpp
  object_assets.cpp
  primitive_meshes.cpp
  shaded_mesh.cpp
  stl_writer.cpp
  ur5_asset.cpp
  urdf_writer.cpp
)
target_link_libraries(slip_asset_gen_lib PUBLIC slip_core PRIVATE slip_options)

add_executable(slip_asset_gen main.cpp)
target_link_libraries(slip_asset_gen PRIVATE slip_asset_gen_lib slip_core slip_options)
