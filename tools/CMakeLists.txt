# One executable per stage; each main only parses options and calls <module>::Run.
function(csi_tool name module)
  add_executable(${name} ${name}/main.cpp)
  target_link_libraries(${name} PRIVATE csi_core ${module})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

csi_tool(csi-inspect csi_inspect)
target_link_libraries(csi-inspect PRIVATE csi_policy)  # --validate reads a checkpoint's tensors
csi_tool(csi-retarget csi_retarget)
csi_tool(csi-label csi_skills)
csi_tool(csi-render csi_render)
csi_tool(csi-train csi_rl)
csi_tool(csi-rollout csi_policy)
csi_tool(csi-match csi_eval)
csi_tool(csi-apd csi_eval)
csi_tool(csi-check csi_eval)
csi_tool(csi-command csi_command)
# The libtorch module it loads on demand (lib/command/torch_module.h) is built with it, and
# binds to the executable's lib/core (one log level, one interrupt flag): export its symbols.
add_dependencies(csi-command csi_command_torch)
set_target_properties(csi-command PROPERTIES ENABLE_EXPORTS ON)
csi_tool(csi-report csi_report)
csi_tool(csi-curves csi_report)
csi_tool(csi-export csi_deploy)
csi_tool(csi-sim2sim csi_sim2sim)
