# One static library per module; dependencies only point down (see ../shared STYLE).
add_subdirectory(core)
add_subdirectory(math)
add_subdirectory(formats)
add_subdirectory(robot)
add_subdirectory(mocap)
add_subdirectory(motion)
add_subdirectory(retarget)
add_subdirectory(inspect)
