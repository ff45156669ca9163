add_subdirectory(env)

# The learning side of csi-train (libtorch). Device-agnostic: tensors follow the device given.
add_library(csi_rl STATIC calm.cpp checkpoint.cpp discriminator_learner.cpp discriminator_windows.cpp distributed.cpp losses.cpp networks.cpp ppo.cpp rollout.cpp skill_sampling.cpp skill_velocity.cpp train.cpp trainer.cpp training_log.cpp
            numerical_health.cpp replay.cpp rollout_storage.cpp train_state.cpp training_eval.cpp training_health.cpp)
target_compile_options(csi_rl PUBLIC ${TORCH_CXX_FLAGS})
target_link_libraries(csi_rl PUBLIC csi_core csi_features ${TORCH_LIBRARIES} PRIVATE csi_rl_env csi_formats csi_eval)

# Data-parallel training over MPI ranks (OpenMPI from Debian); without it csi-train is one rank.
if(MPI_CXX_FOUND)
  target_compile_definitions(csi_rl PRIVATE CSI_WITH_MPI)
  target_link_libraries(csi_rl PRIVATE MPI::MPI_CXX)
  message(STATUS "csi-train: MPI data parallelism with ${MPI_CXX_LIBRARIES}")
else()
  message(STATUS "csi-train: built without MPI (one rank)")
endif()
