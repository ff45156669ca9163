# The learning side of csi-train (libtorch): PPO, the discriminator, storage, the runner.
add_library(csi_rl STATIC calm.cpp discriminator_learner.cpp distributed.cpp discriminator_windows.cpp losses.cpp ppo.cpp skill_sampling.cpp
            skill_velocity.cpp train.cpp trainer.cpp training_log.cpp numerical_health.cpp replay.cpp rollout_storage.cpp
            train_state.cpp training_eval.cpp training_health.cpp)
target_link_libraries(csi_rl PUBLIC csi_policy PRIVATE csi_env csi_formats csi_eval)

# Data-parallel training over MPI ranks (OpenMPI from Debian); without it csi-train is one rank.
if(MPI_CXX_FOUND)
  target_compile_definitions(csi_rl PRIVATE CSI_WITH_MPI)
  target_link_libraries(csi_rl PRIVATE MPI::MPI_CXX)
  message(STATUS "csi-train: MPI data parallelism with ${MPI_CXX_LIBRARIES}")
else()
  message(STATUS "csi-train: built without MPI (one rank)")
endif()
