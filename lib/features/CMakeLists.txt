# Features of robot states (no physics, no libtorch): the discriminator state, the policy
# observation, the reference clips and their windows. Below rl and eval, which both measure
# motion in these terms (csi-match and csi-apd without Bullet or libtorch).
add_library(csi_features STATIC features.cpp reference.cpp)
target_link_libraries(csi_features PUBLIC csi_core csi_math csi_robot csi_formats)
