#include "deploy/deploy_config.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <map>

#include "core/version.h"
#include "features/features.h"

namespace csi::deploy {

namespace {

nlohmann::json Field(const std::string& name, int offset, int size, const std::string& frame, const std::string& units,
                     const std::string& description) {
  return {{"name", name}, {"offset", offset}, {"size", size}, {"frame", frame}, {"units", units},
          {"description", description}};
}

// The layout of features::PolicyObservation, field by field, with what each holds.
nlohmann::json ObservationFields(const robot::Robot& robot, bool linear_velocity) {
  static const std::map<std::string, std::array<const char*, 3>> kWhat = {
      {"previous_action", {"joint order", "action", "the graph's `action` output of the previous control step (0 at the start)"}},
      {"root_linear_velocity", {"heading (root yaw about world z)", "m/s", "root velocity; x forward, y left, z up"}},
      {"root_angular_velocity", {"heading (root yaw about world z)", "rad/s", "root angular velocity; z is the yaw rate"}},
      {"projected_gravity", {"root", "unit vector", "world (0, 0, -1) expressed in the root frame"}},
      {"joint_positions", {"joint order", "rad (m for prismatic)", "measured joint positions"}},
      {"joint_velocities", {"joint order", "rad/s (m/s for prismatic)", "measured joint velocities"}}};
  nlohmann::json fields = nlohmann::json::array();
  for (const auto& f : features::ObservationLayout(robot, linear_velocity)) {
    const auto& what = kWhat.at(f["name"].get<std::string>());
    fields.push_back(Field(f["name"], f["offset"], f["size"], what[0], what[1], what[2]));
  }
  return fields;
}

void Emit(YAML::Emitter& out, const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::object:
      out << YAML::BeginMap;
      for (const auto& [key, value] : json.items()) {
        out << YAML::Key << key << YAML::Value;
        Emit(out, value);
      }
      out << YAML::EndMap;
      break;
    case nlohmann::json::value_t::array: {
      bool scalars = true;
      for (const auto& v : json) scalars = scalars && !v.is_structured();
      if (scalars) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& v : json) Emit(out, v);
      out << YAML::EndSeq;
      break;
    }
    case nlohmann::json::value_t::string: out << json.get<std::string>(); break;
    case nlohmann::json::value_t::boolean: out << json.get<bool>(); break;
    case nlohmann::json::value_t::number_integer: out << json.get<int64_t>(); break;
    case nlohmann::json::value_t::number_unsigned: out << json.get<uint64_t>(); break;
    case nlohmann::json::value_t::number_float: {
      const double d = json.get<double>();
      if (std::isinf(d)) out << (d > 0 ? ".inf" : "-.inf");
      else if (std::isnan(d)) out << ".nan";
      else out << d;
      break;
    }
    default: out << YAML::Null; break;
  }
}

}  // namespace

nlohmann::json DeployConfig(const DeployConfigInputs& in) {
  const nlohmann::json& header = *in.checkpoint_header;
  const robot::Robot& robot = *in.robot;
  const ExportedPolicy& policy = *in.policy;
  const nlohmann::json env = header.value("env", nlohmann::json::object());
  const double physics_dt = env.value("physics_dt", 0.005);
  const int steps_per_control = env.value("physics_steps_per_control", 4);
  const double gain_scale = env.value("gain_scale", 1.0);

  nlohmann::json joints = nlohmann::json::array();
  for (int q = 0; q < robot.model.nq(); ++q) {
    const robot::JointConfig& c = robot.config.joints[q];
    const double limit = robot.TorqueLimit(q);
    joints.push_back({{"name", c.name},
                      {"default_position", c.default_pos},
                      {"kp", c.kp * gain_scale},
                      {"kd", c.kd * gain_scale},
                      {"torque_limit", std::isfinite(limit) ? nlohmann::json(limit) : nlohmann::json(nullptr)}});
  }
  nlohmann::json skills = nlohmann::json::array();
  for (size_t i = 0; i < in.skills.size(); ++i) {
    skills.push_back({{"index", i}, {"name", in.skills[i].name}, {"captions", in.skills[i].captions}});
  }
  const bool latent = policy.skill_input == "latent";
  return {
      {"format", kDeployConfigFormat},
      {"format_version", kDeployConfigVersion},
      {"policy",
       {{"file", in.policy_file},
        {"format", in.policy_format},
        {"inputs",
         {{{"name", kObservationInput}, {"shape", {"batch", policy.observation_size}}, {"dtype", "float32"},
           {"description", "raw observation (observation.fields); the normaliser is inside the graph"}},
          {{"name", kSkillInput}, {"shape", {"batch", policy.skill_size}}, {"dtype", "float32"},
           {"description", latent ? "CALM latent (unit vector of the motion encoder's space)"
                                  : "one-hot row of the commanded skill (skills[].index)"}}}},
        {"outputs",
         {{{"name", kActionOutput}, {"shape", {"batch", policy.action_size}}, {"dtype", "float32"},
           {"description", "mean action; the next observation's previous_action"}},
          {{"name", kTargetsOutput}, {"shape", {"batch", policy.action_size}}, {"dtype", "float32"},
           {"description", "PD position targets = default_position + action.scale * action, joint order"}}}}}},
      {"robot",
       {{"name", robot.config.name},
        {"config", in.robot_config},
        {"urdf", robot.config.urdf},
        {"floating_base", robot.config.floating_base},
        {"base_height", robot.config.base_height}}},
      {"joints", joints},
      {"action", {{"scale", policy.action_scale}, {"offset", "joints[].default_position"}}},
      {"control",
       {{"policy_rate_hz", 1.0 / (physics_dt * steps_per_control)},
        {"pd_rate_hz", 1.0 / physics_dt},
        {"physics_dt", physics_dt},
        {"pd_steps_per_policy_step", steps_per_control},
        {"pd_law", "tau = clamp(kp (target - q) - kd qd, -torque_limit, torque_limit)"}}},
      // The simulator the policy was trained in (csi's Bullet world), for sim-to-sim checks.
      {"simulation",
       {{"engine", "bullet"},
        {"friction", env.value("friction", 1.0)},
        {"armature", env.value("armature", 0.01)},
        {"self_collision", env.value("self_collision", false)},
        {"start_height", features::MountHeight(robot)},
        {"randomization", env.value("randomization", nlohmann::json::object())}}},
      {"observation", {{"size", policy.observation_size}, {"fields", ObservationFields(robot, env.value("policy_linear_velocity", true))}}},
      {"skill_input", latent ? "latent" : "one_hot"},
      {"skills", skills},
      {"producer",
       {{"tool", "csi-export"},
        {"version", core::kVersion},
        {"git_commit", core::kGitCommit},
        {"checkpoint", in.checkpoint_path},
        {"iteration", header.value("iteration", 0)},
        {"env_steps", header.value("env_steps", int64_t{0})},
        {"method", header.value("method", std::string("csi"))},
        {"dataset", header.value("dataset", std::string())},
        {"trained_by", header.value("producer", nlohmann::json::object())}}},
  };
}

std::string ToYaml(const nlohmann::json& json) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  Emit(out, json);
  return std::string(out.c_str()) + "\n";
}

}  // namespace csi::deploy
