add_subdirectory(env)

# The learning side of csi-train (libtorch). Device-agnostic: tensors follow the device given.
add_library(csi_rl STATIC checkpoint.cpp losses.cpp networks.cpp ppo.cpp rollout.cpp train.cpp)
target_compile_options(csi_rl PUBLIC ${TORCH_CXX_FLAGS})
target_link_libraries(csi_rl PUBLIC csi_core ${TORCH_LIBRARIES} PRIVATE csi_rl_env csi_formats)
