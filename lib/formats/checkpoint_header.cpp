#include "formats/checkpoint_header.h"

#include <set>

#include "core/error.h"
#include "core/atomic_file.h"
#include "core/json.h"

namespace csi::formats {
namespace {

std::vector<HeaderKey> MakeKeys() {
  return {
      {"format", "string", true, "`checkpoint`"},
      {"format_version", "integer", true, "layout version; outside what the reader reads: refused, naming `retrain`"},
      {"producer", "object", false, "`tool`, `version`, `git_commit`, `options` of the csi-train that wrote it"},
      {"method", "string", true, "`csi`, `baseline-i`, `baseline-ii`, `camp` or `calm`"},
      {"robot", "string", true, "the robot's name (its shipped yaml unless the run named one)"},
      {"dataset", "string", true, "the dataset the run trained on, as given"},
      {"iteration", "integer", true, "training iterations done"},
      {"env_steps", "integer", true, "environment steps done, all ranks"},
      {"observation_size", "integer", true, "the policy's observation o"},
      {"action_size", "integer", true, "PD targets, one per actuated joint"},
      {"label_names", "array", true, "the skills, in label order"},
      {"state_layout", "array", true, "the discriminator state's segments `{name, offset, size}`"},
      {"discriminator_states", "integer", false, "K states per discriminator window (default 2)"},
      {"blind_policy", "boolean", false, "the policy saw a zero skill input (default false)"},
      {"env", "object", false, "the environment options trained in (defaults when absent)"},
      {"latent_size", "integer", false, "CALM: the latent's size (required for calm)"},
      {"window", "integer", false, "CALM: states per encoder window (required for calm)"},
      {"robot_config", "string", false, "the robot yaml trained on (relative to the source tree inside it)"},
      {"slim", "boolean", false, "written without the optimiser states (csi-export --slim_checkpoint)"},
      {"retrain", "string", false, "the command that retrains it (a shipped model's make target)"},
      {"init", "object", false, "csi-train --init: the `checkpoint`, `label_names`, `env_steps` it began from, `new_skills` and `started_as`"},
  };
}

bool HasType(const nlohmann::json& value, const std::string& type) {
  if (type == "string") return value.is_string();
  if (type == "integer") return value.is_number_integer();
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "boolean") return value.is_boolean();
  return false;
}

const char* Article(const std::string& noun) { return std::string("aeiou").find(noun[0]) != std::string::npos ? "an " : "a "; }

[[noreturn]] void Refuse(const std::string& where, const std::string& what) {
  throw core::FormatError(where + ": " + what, "checkpoints are written by csi-train; this one is damaged or foreign");
}

void RequirePositive(const nlohmann::json& header, const char* key, const std::string& where) {
  if (header.contains(key) && header[key].get<int64_t>() <= 0) {
    Refuse(where, std::string(key) + " " + header[key].dump() + " is not positive");
  }
}

// How to get a checkpoint this build reads: the command recorded with it (a shipped model's make
// target), else csi-train again with the options its producer record holds.
std::string RetrainHint(const nlohmann::json& header) {
  if (header.contains("retrain") && header["retrain"].is_string()) return "retrain it: " + header["retrain"].get<std::string>();
  return "retrain it with csi-train and the options of its sidecar's producer record";
}

}  // namespace

void CheckCheckpointVersion(const nlohmann::json& header, const std::string& where) {
  const int version = header["format_version"].get<int>();
  if (version >= kOldestCheckpointVersion && version <= kCheckpointVersion) return;
  const std::string range = kOldestCheckpointVersion == kCheckpointVersion
                                ? std::to_string(kCheckpointVersion)
                                : std::to_string(kOldestCheckpointVersion) + " to " + std::to_string(kCheckpointVersion);
  if (version > kCheckpointVersion) {
    throw core::FormatError(where + ": checkpoint format_version " + std::to_string(version) +
                                " is newer than this build reads (" + range + ")",
                            "update csi, or " + RetrainHint(header) + " with this one");
  }
  throw core::FormatError(where + ": checkpoint format_version " + std::to_string(version) +
                              " is older than this build reads (" + range + ")",
                          RetrainHint(header));
}

const std::vector<HeaderKey>& CheckpointHeaderKeys() {
  static const std::vector<HeaderKey> keys = MakeKeys();
  return keys;
}

void ValidateCheckpointHeader(const nlohmann::json& header, const std::string& where) {
  if (!header.is_object() || header.value("format", nlohmann::json()) != kCheckpointFormat) {
    Refuse(where, "not a checkpoint header (format " +
                      (header.is_object() ? header.value("format", nlohmann::json()).dump() : header.type_name()) + ")");
  }
  for (const HeaderKey& key : CheckpointHeaderKeys()) {
    if (!header.contains(key.name)) {
      if (key.required) Refuse(where, "no " + key.name + " (" + key.description + ")");
      continue;
    }
    if (!HasType(header[key.name], key.type)) {
      Refuse(where, key.name + " " + header[key.name].dump().substr(0, 60) + " is not " + Article(key.type) + key.type);
    }
  }
  CheckCheckpointVersion(header, where);
  for (const char* key : {"observation_size", "action_size", "latent_size", "window"}) RequirePositive(header, key, where);
  for (const char* key : {"iteration", "env_steps"}) {
    if (header[key].get<int64_t>() < 0) Refuse(where, std::string(key) + " " + header[key].dump() + " is negative");
  }
  if (header.contains("discriminator_states") &&
      (header["discriminator_states"].get<int64_t>() < 2 || header["discriminator_states"].get<int64_t>() > 600)) {
    Refuse(where, "discriminator_states " + header["discriminator_states"].dump() + " is outside [2, 600] (csi-train's range)");
  }
  // Sizes bounded before any network is built from them (a 1e9 observation would be one allocation).
  for (const char* key : {"observation_size", "action_size", "latent_size", "window"}) {
    if (header.contains(key) && header[key].get<int64_t>() > 100000) {
      Refuse(where, std::string(key) + " " + header[key].dump() + " is over 100000");
    }
  }
  static const std::set<std::string> kMethods = {"csi", "baseline-i", "baseline-ii", "camp", "calm"};
  if (!kMethods.count(header["method"].get<std::string>())) {
    Refuse(where, "method " + header["method"].dump() + " is not csi, baseline-i, baseline-ii, camp or calm");
  }
  const nlohmann::json& labels = header["label_names"];
  if (labels.empty()) Refuse(where, "label_names is empty");
  for (const auto& name : labels) {
    if (!name.is_string()) Refuse(where, "label_names holds " + name.dump() + ", not a name");
  }
  int64_t offset = 0;
  for (const auto& segment : header["state_layout"]) {
    const bool ok = segment.is_object() && segment.value("name", nlohmann::json()).is_string() &&
                    segment.value("size", nlohmann::json()).is_number_integer() &&
                    segment.value("offset", nlohmann::json()).is_number_integer() &&
                    segment["size"].get<int64_t>() > 0 && segment["offset"].get<int64_t>() == offset;
    if (!ok) Refuse(where, "state_layout segment " + segment.dump() + " is not {name, offset " + std::to_string(offset) + ", size > 0}");
    offset += segment["size"].get<int64_t>();
  }
  if (offset == 0) Refuse(where, "state_layout is empty");
  if (header["method"] == "calm") {
    for (const char* key : {"latent_size", "window"}) {
      if (!header.contains(key)) Refuse(where, std::string("a calm checkpoint without ") + key);
    }
  }
}

nlohmann::json ReadCheckpointHeader(const std::string& checkpoint_path) {
  if (!core::FileExists(checkpoint_path)) throw core::InputError("no such checkpoint: '" + checkpoint_path + "'");
  const std::string sidecar = checkpoint_path + ".json";
  if (!core::FileExists(sidecar)) throw core::InputError("no checkpoint sidecar '" + sidecar + "'", "copy it with the .pt");
  const nlohmann::json header = core::ParseJson(core::ReadFile(sidecar), sidecar);
  ValidateCheckpointHeader(header, sidecar);
  return header;
}

}  // namespace csi::formats
