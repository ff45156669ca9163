# Bullet's CMake config gives variables, not targets, and a relative include directory.
find_package(Bullet REQUIRED CONFIG)
add_library(csi_sim STATIC simulation.cpp)
target_include_directories(csi_sim PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIRS})
# BULLET_LIBRARIES also names BulletInverseDynamics (in libbullet-extras-dev), which we do not use.
target_link_libraries(csi_sim PUBLIC csi_core csi_robot PRIVATE BulletDynamics BulletCollision LinearMath)
