add_subdirectory(slipsim)
add_subdirectory(asset_gen)
