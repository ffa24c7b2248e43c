add_subdirectory(common)
add_subdirectory(ehl)
add_subdirectory(bearing)
