include(GoogleTest)

# Third-party data lives beside the repository (../shared/data); tests that need it skip
# with a message when it is absent.
set(CSI_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Third-party test data")
# Debian's python3 (with python3-numpy), not a user's pyenv or virtualenv.
find_program(PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PYTHON3 python3)

# csi_test(<module> <name> SOURCES ... LIBS ... [LABELS ...]): one GoogleTest executable whose
# cases become CTest tests named <module>/<Suite>.<Case>.
function(csi_test module name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  set(target test_${module}_${name})
  add_executable(${target} ${T_SOURCES})
  target_link_libraries(${target} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    CSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CSI_SHARED_DATA="${CSI_SHARED_DATA}"
    CSI_PYTHON3="${PYTHON3}" CSI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} TEST_PREFIX "${module}/" DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}")
endfunction()

csi_test(core core SOURCES core/error_test.cpp core/options_test.cpp core/atomic_file_test.cpp core/csv_table_test.cpp core/text_limits_test.cpp
  core/progress_test.cpp core/thread_pool_test.cpp core/cpu_load_test.cpp LIBS csi_core)
csi_test(formats formats SOURCES formats/npy_test.cpp formats/zip_test.cpp formats/artifact_test.cpp formats/checkpoint_header_test.cpp formats/contents_test.cpp
  LIBS csi_formats)
csi_test(formats numpy SOURCES formats/numpy_interop_test.cpp LIBS csi_formats)
csi_test(math rotation SOURCES math/rotation_test.cpp LIBS csi_math)
csi_test(charts charts SOURCES charts/charts_test.cpp LIBS csi_charts opencv_imgcodecs)
csi_test(robot robot SOURCES robot/urdf_loader_test.cpp robot/kinematics_test.cpp robot/robot_config_test.cpp
  LIBS csi_robot)
csi_test(robot vendor SOURCES robot/vendor_urdf_test.cpp LIBS csi_robot tinyxml LABELS shared-data)

# Shell tests of each tool: success and every documented failure exit code.
add_test(NAME tools/csi-inspect COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_inspect_test.sh
  $<TARGET_FILE:csi-inspect> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:csi-retarget>)

csi_test(mocap mocap SOURCES mocap/mocap_test.cpp mocap/fbx_bounds_test.cpp LIBS csi_mocap)
csi_test(motion retarget SOURCES motion/retarget_test.cpp LIBS csi_motion)
csi_test(motion families SOURCES motion/skeleton_families_test.cpp LIBS csi_motion)
csi_test(motion shared SOURCES motion/shared_data_test.cpp LIBS csi_motion LABELS shared-data)
add_test(NAME tools/csi-retarget COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_retarget_test.sh
  $<TARGET_FILE:csi-retarget> ${PROJECT_SOURCE_DIR})
csi_test(skills label SOURCES skills/label_test.cpp LIBS csi_skills csi_robot csi_motion)
csi_test(skills shared SOURCES skills/shared_data_test.cpp LIBS csi_skills LABELS shared-data)
add_test(NAME tools/csi-label COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_label_test.sh
  $<TARGET_FILE:csi-label> ${PROJECT_SOURCE_DIR})
csi_test(render render SOURCES render/render_test.cpp LIBS csi_render csi_robot csi_formats csi_features)
add_test(NAME tools/csi-render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_render_test.sh
  $<TARGET_FILE:csi-render> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:csi-retarget>)
csi_test(sim simulation SOURCES sim/simulation_test.cpp LIBS csi_sim csi_motion csi_mocap)
csi_test(env env SOURCES env/env_test.cpp LIBS csi_env csi_skills csi_motion)
csi_test(env randomization SOURCES env/domain_randomization_test.cpp LIBS csi_env)
csi_test(env fall_starts SOURCES env/fall_starts_test.cpp LIBS csi_env csi_skills)
csi_test(rl losses SOURCES rl/losses_test.cpp LIBS csi_rl)
csi_test(rl ppo SOURCES rl/ppo_test.cpp LIBS csi_rl)
csi_test(rl rollout_storage SOURCES rl/rollout_storage_test.cpp LIBS csi_rl)
csi_test(rl discriminator_learner SOURCES rl/discriminator_learner_test.cpp LIBS csi_rl)
csi_test(policy checkpoint SOURCES policy/checkpoint_test.cpp LIBS csi_policy)
csi_test(rl training_health SOURCES rl/training_health_test.cpp LIBS csi_rl)
csi_test(rl numerical_health SOURCES rl/numerical_health_test.cpp LIBS csi_rl)
csi_test(rl training_eval SOURCES rl/training_eval_test.cpp LIBS csi_rl)
csi_test(rl training_log SOURCES rl/training_log_test.cpp LIBS csi_rl)
csi_test(rl schedules SOURCES rl/schedules_test.cpp LIBS csi_rl csi_env csi_skills)
csi_test(rl resume SOURCES rl/resume_test.cpp LIBS csi_rl csi_env csi_skills)
add_test(NAME tools/csi-train COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_train_test.sh
  $<TARGET_FILE:csi-train> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:csi-label> ${PYTHON3})
if(CSI_HAVE_MUJOCO)
  csi_test(sim mujoco SOURCES sim/mujoco_test.cpp LIBS csi_sim)
endif()
csi_test(sim vendor SOURCES sim/vendor_sim_test.cpp LIBS csi_sim LABELS shared-data)
csi_test(eval evaluate SOURCES eval/evaluate_test.cpp LIBS csi_eval csi_skills csi_features csi_robot)
add_test(NAME tools/csi-evaluation COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_eval_test.sh
  ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME tools/damaged-artifacts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/damaged_artifacts_test.sh
  ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${PYTHON3})
csi_test(language language SOURCES language/language_test.cpp LIBS csi_language_nli)
add_test(NAME tools/csi-command COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_command_test.sh
  ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${PYTHON3})
add_test(NAME tools/pipelines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/pipeline_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# Every method on every task at smoke scale, on stand-in mocap made from the shared data.
add_test(NAME tools/experiments-smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/experiments_smoke_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(tools/experiments-smoke PROPERTIES LABELS "slow;shared-data" SKIP_RETURN_CODE 77 TIMEOUT 3600)
# MPI data parallelism: the equivalence program and the csi-train runs under mpirun.
add_executable(mpi_equivalence rl/mpi_equivalence.cpp)
target_link_libraries(mpi_equivalence PRIVATE csi_rl)
if(MPI_CXX_FOUND)
  target_compile_definitions(mpi_equivalence PRIVATE CSI_WITH_MPI)
endif()
add_test(NAME tools/mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/mpi_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME tools/learning-check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/learning_check_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(tools/learning-check PROPERTIES LABELS slow TIMEOUT 1800)
add_test(NAME tools/learning-check-aliengo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/locomotion_check_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} aliengo reference/amp_for_hardware_aliengo)
set_tests_properties(tools/learning-check-aliengo PROPERTIES LABELS "locomotion;shared-data" TIMEOUT 5400)
add_test(NAME tools/learning-check-humanoid COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/locomotion_check_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} humanoid mocap/cmu)
set_tests_properties(tools/learning-check-humanoid PROPERTIES LABELS "locomotion;shared-data" TIMEOUT 10800)
add_test(NAME tools/csi-check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_check_test.sh $<TARGET_FILE:csi-check>)
add_test(NAME tools/locomotion-smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/locomotion_smoke_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(tools/locomotion-smoke PROPERTIES LABELS shared-data TIMEOUT 900)
csi_test(rl calm SOURCES rl/calm_test.cpp LIBS csi_rl csi_skills csi_features)
csi_test(rl skill_sampling SOURCES rl/skill_sampling_test.cpp LIBS csi_rl csi_env)
csi_test(rl discriminator_windows SOURCES rl/discriminator_windows_test.cpp LIBS csi_rl csi_skills csi_features)
# csi-export: the exported graphs against csi's own policy (OpenCV DNN, torch::jit), and the tool.
find_package(OpenCV REQUIRED COMPONENTS core dnn)
csi_test(deploy export SOURCES deploy/export_test.cpp LIBS csi_deploy csi_robot yaml-cpp ${OpenCV_LIBS})
# Every shipped controller under models/: its ONNX against its slim checkpoint along a rollout.
csi_test(deploy shipped_models SOURCES deploy/shipped_models_test.cpp LIBS csi_policy csi_env csi_robot ${OpenCV_LIBS})
add_test(NAME tools/csi-export COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_export_test.sh
  ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${PYTHON3})
add_test(NAME tools/csi-sim2sim COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csi_sim2sim_test.sh
  ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${PYTHON3})
csi_test(report claims SOURCES report/claims_test.cpp LIBS csi_report)
csi_test(report curves SOURCES report/curves_test.cpp LIBS csi_report)

# Every parser's fuzz target; here (without CSI_FUZZ) each replays its kept corpus.
add_subdirectory(fuzz)
# The include graph of lib/ follows the layers of STYLE.md (no new arrows).
add_test(NAME tools/layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/layering_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tools/docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/docs_test.sh ${PROJECT_SOURCE_DIR})
# The value-level probe at smoke scale (every input kind twice; `make probe-values` runs 5,000).
add_test(NAME tools/probe-values COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/probe/probe_values.py
  --bin ${PROJECT_BINARY_DIR}/bin --src ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/probe
  --shared ${PROJECT_SOURCE_DIR}/../shared/data --mutants 36 --seed 2)
set_tests_properties(tools/probe-values PROPERTIES TIMEOUT 600)
# Every tool's docs page carries its --help as the options table.
add_test(NAME tools/tool-docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/tool_docs_test.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
