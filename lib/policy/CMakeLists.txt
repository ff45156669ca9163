# What a trained policy needs to act, and nothing of training: the networks and normalisers, the
# checkpoint, CALM's motion encoder, the rollout loop (csi-rollout). csi-train, csi-command and
# csi-export share it. Device-agnostic: tensors follow the device given.
add_library(csi_policy STATIC checkpoint.cpp motion_encoder.cpp networks.cpp rollout.cpp)
target_compile_options(csi_policy PUBLIC ${TORCH_CXX_FLAGS})
target_link_libraries(csi_policy PUBLIC csi_core csi_features ${TORCH_LIBRARIES} PRIVATE csi_env csi_formats)
