# slip_viewer: `slipsim view` (GLFW window, OpenGL renderer, Dear ImGui HUD). The ImGui GLFW and
# OpenGL 3 backends are built from the sources libimgui-dev ships (SLIP_IMGUI_BACKENDS_DIR), with
# libepoxy as their GL loader; libimgui itself comes from the package (PkgConfig::IMGUI).
add_library(slip_imgui_backends STATIC
  ${SLIP_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${SLIP_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
)
find_path(SLIP_IMGUI_BACKEND_HEADERS imgui_impl_glfw.h HINTS ${IMGUI_INCLUDEDIR} ${IMGUI_INCLUDE_DIRS}
  PATH_SUFFIXES imgui/backends backends REQUIRED)
target_include_directories(slip_imgui_backends SYSTEM PUBLIC ${SLIP_IMGUI_BACKEND_HEADERS})
target_compile_definitions(slip_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(slip_imgui_backends PRIVATE -include epoxy/gl.h -w)
target_link_libraries(slip_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::EPOXY)

add_library(slip_viewer angle_plot.cpp tactile_heatmap.cpp viewer.cpp viewer_hud.cpp)
target_link_libraries(slip_viewer PUBLIC slip_scene_player PRIVATE slip_render slip_imgui_backends slip_controllers)
