# Features of robot states (no physics): what csi-match and csi-apd may use without Bullet.
add_library(csi_rl_features STATIC features.cpp reference.cpp)
target_link_libraries(csi_rl_features PUBLIC csi_core csi_robot csi_formats)

# The only code that touches lib/sim: environments for csi-train and csi-rollout.
add_library(csi_rl_env STATIC env.cpp vec_env.cpp)
target_link_libraries(csi_rl_env PUBLIC csi_rl_features csi_sim)
