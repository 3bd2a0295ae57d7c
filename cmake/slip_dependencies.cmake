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
