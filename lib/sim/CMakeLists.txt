# Bullet's CMake config gives variables, not targets, and a relative include directory.
find_package(Bullet REQUIRED CONFIG)
# MuJoCo (libmujoco-dev, which scripts/install-deps.sh installs): the second simulator exported
# policies are checked in; optional only so that a machine without the package still builds.
# Debian 12's mujocoConfig.cmake names /usr/include/libqhull_r/, which no package installs (the
# generate step fails), so the library and header are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY NAMES mujoco libmujoco.so.2.2.2)
set(sim_sources simulation.cpp physics.cpp pd_law.cpp)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  list(APPEND sim_sources mujoco_simulation.cpp)
  set(CSI_HAVE_MUJOCO ON CACHE INTERNAL "MuJoCo found: lib/sim has MujocoSimulation")
else()
  message(WARNING "libmujoco-dev not found: no MuJoCo simulator (scripts/install-deps.sh installs it)")
  set(CSI_HAVE_MUJOCO OFF CACHE INTERNAL "MuJoCo found: lib/sim has MujocoSimulation")
endif()
add_library(csi_sim STATIC ${sim_sources})
target_include_directories(csi_sim PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIRS})
# BULLET_LIBRARIES also names BulletInverseDynamics (in libbullet-extras-dev), which we do not use.
target_link_libraries(csi_sim PUBLIC csi_core csi_robot PRIVATE BulletDynamics BulletCollision LinearMath)
if(CSI_HAVE_MUJOCO)
  target_include_directories(csi_sim PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(csi_sim PRIVATE ${MUJOCO_LIBRARY})
  target_compile_definitions(csi_sim PUBLIC CSI_HAVE_MUJOCO)
endif()
