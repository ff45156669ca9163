# One executable per stage; each main only parses options and calls <module>::Run.
function(csi_tool name module)
  add_executable(${name} ${name}/main.cpp)
  target_link_libraries(${name} PRIVATE csi_core ${module})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

csi_tool(csi-inspect csi_inspect)
csi_tool(csi-retarget csi_retarget)
csi_tool(csi-label csi_skills)
csi_tool(csi-render csi_render)
csi_tool(csi-train csi_rl)
