add_subdirectory(env)

# What a trained policy needs to act, and nothing of training: the networks and normalisers, the
# checkpoint, CALM's conditioning, the rollout loop (csi-rollout), ranks (the normalisers merge
# over them). csi-command and csi-export link this, not csi_rl. Device-agnostic: tensors follow
# the device given.
add_library(csi_rl_policy STATIC calm.cpp checkpoint.cpp distributed.cpp networks.cpp rollout.cpp)
target_compile_options(csi_rl_policy PUBLIC ${TORCH_CXX_FLAGS})
target_link_libraries(csi_rl_policy PUBLIC csi_core csi_features ${TORCH_LIBRARIES} PRIVATE csi_rl_env csi_formats)

# The learning side of csi-train (libtorch): PPO, the discriminator, storage, the runner.
add_library(csi_rl STATIC discriminator_learner.cpp discriminator_windows.cpp losses.cpp ppo.cpp skill_sampling.cpp
            skill_velocity.cpp train.cpp trainer.cpp training_log.cpp numerical_health.cpp replay.cpp rollout_storage.cpp
            train_state.cpp training_eval.cpp training_health.cpp)
target_link_libraries(csi_rl PUBLIC csi_rl_policy PRIVATE csi_rl_env csi_formats csi_eval)

# Data-parallel training over MPI ranks (OpenMPI from Debian); without it csi-train is one rank.
if(MPI_CXX_FOUND)
  target_compile_definitions(csi_rl_policy PRIVATE CSI_WITH_MPI)
  target_link_libraries(csi_rl_policy PRIVATE MPI::MPI_CXX)
  message(STATUS "csi-train: MPI data parallelism with ${MPI_CXX_LIBRARIES}")
else()
  message(STATUS "csi-train: built without MPI (one rank)")
endif()
