# The only library that touches lib/sim: environments for csi-train and csi-rollout.
add_library(csi_env STATIC env.cpp fall_starts.cpp vec_env.cpp)
target_link_libraries(csi_env PUBLIC csi_features csi_sim)
