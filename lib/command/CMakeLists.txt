# csi-command: language-directed skill control (lib/language + csi-rollout's schedule hook).
add_library(csi_command STATIC command.cpp)
target_link_libraries(csi_command PUBLIC csi_core PRIVATE csi_language_nli csi_rl_policy csi_sim csi_formats)
