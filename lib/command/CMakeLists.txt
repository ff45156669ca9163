# csi-command: language-directed skill control (lib/language + csi-rollout's schedule hook).
# csi_command itself links no libtorch; what needs it (the NLI backend, the policy's rollout) is
# the module csi_command_torch, which csi-command loads with dlopen when a command needs it
# (torch_module.h), from lib/csi/ beside bin/.
add_library(csi_command STATIC command.cpp torch_module_loader.cpp)
target_link_libraries(csi_command PUBLIC csi_core PRIVATE csi_language csi_formats ${CMAKE_DL_LIBS})

add_library(csi_command_torch MODULE torch_module.cpp)
target_link_libraries(csi_command_torch PRIVATE csi_language_nli csi_policy csi_env csi_formats)
set_target_properties(csi_command_torch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/csi)
install(TARGETS csi_command_torch LIBRARY DESTINATION lib/csi)
