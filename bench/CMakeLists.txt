# Benchmark programs: they print figures and ratios; speed targets live here, not in tests.
function(csi_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

csi_bench(retarget_bench csi_motion)
csi_bench(render_bench csi_render)
csi_bench(sim_bench csi_sim)
csi_bench(env_bench csi_rl_env)
csi_bench(train_bench csi_rl csi_skills csi_rl_env csi_formats)
csi_bench(eval_bench csi_eval csi_formats)
csi_bench(language_bench csi_language csi_language_nli csi_skills)
