# All third-party dependencies, found in one place (each is a Debian package listed in
# tools/debian-packages.txt). Bullet precision is chosen here and nowhere else.
find_package(PkgConfig REQUIRED)

# Bullet in double precision: bullet-float64.pc links the *-float64 libraries and adds
# -DBT_USE_DOUBLE_PRECISION. Mixing it with the float build is a silent ABI bug.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
add_library(slip_bullet INTERFACE)
target_link_libraries(slip_bullet INTERFACE PkgConfig::BULLET)

pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Open MPI: runs spread over processes (engine/scale); its C API, from C++
find_package(MPI REQUIRED COMPONENTS CXX)

# The learned model: LibTorch (libtorch-dev; libopenblas0-pthread gives it a fast BLAS) and HDF5 (C API)
# for datasets.
find_package(Torch REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
add_library(slip_torch INTERFACE)
target_link_libraries(slip_torch INTERFACE ${TORCH_LIBRARIES})
target_include_directories(slip_torch SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
add_library(slip_hdf5 INTERFACE)
target_link_libraries(slip_hdf5 INTERFACE PkgConfig::HDF5)

# Rendering: OpenGL 3.3 core through libepoxy (GL and EGL entry points), GLFW windows, EGL headless
# contexts, Dear ImGui (its GLFW/OpenGL3 backends are built from the sources libimgui-dev ships),
# stb_image_write for PNG frames.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
set(SLIP_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
  CACHE PATH "Dear ImGui backend sources shipped by libimgui-dev")
