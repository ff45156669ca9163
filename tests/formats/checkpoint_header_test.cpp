// The checkpoint sidecar's one check: a header as csi-train writes it passes; each damage is
// refused with exit 4's error naming the key and its value; the README documents every key;
// reading a sidecar refuses a missing, broken, foreign or too-new one.
#include "formats/checkpoint_header.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "test_util.h"

namespace csi::formats {
namespace {

nlohmann::json Good() {
  return {{"format", "checkpoint"}, {"format_version", 1}, {"method", "csi"}, {"robot", "aliengo"},
          {"dataset", "dataset.npz"}, {"iteration", 50}, {"env_steps", 409600}, {"observation_size", 45},
          {"action_size", 12}, {"label_names", {"Trot", "Pace"}}, {"discriminator_states", 2},
          {"state_layout", {{{"name", "h"}, {"offset", 0}, {"size", 1}}, {{"name", "R_r"}, {"offset", 1}, {"size", 6}}}},
          {"env", {{"action_scale", 1.0}}}, {"blind_policy", false}};
}

// The message ValidateCheckpointHeader gives `header`, or "" when it passes.
std::string Refusal(const nlohmann::json& header) {
  try {
    ValidateCheckpointHeader(header, "run/checkpoint_50.pt.json");
  } catch (const core::FormatError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointHeader, AHeaderAsCsiTrainWritesItPasses) {
  EXPECT_EQ(Refusal(Good()), "");
  nlohmann::json older = Good();  // before discriminator_states, env and blind_policy were recorded
  for (const char* key : {"discriminator_states", "env", "blind_policy"}) older.erase(key);
  EXPECT_EQ(Refusal(older), "");
  nlohmann::json calm = Good();
  calm["method"] = "calm";
  calm["latent_size"] = 64;
  calm["window"] = 10;
  EXPECT_EQ(Refusal(calm), "");
}

TEST(CheckpointHeader, EachDamageIsRefusedNamingTheKeyAndValue) {
  const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> damages = {
      {[](nlohmann::json& h) { h["format"] = "dataset"; }, "not a checkpoint header (format \"dataset\")"},
      {[](nlohmann::json& h) { h = nlohmann::json::array(); }, "not a checkpoint header (format array)"},
      {[](nlohmann::json& h) { h.erase("method"); }, "no method"},
      {[](nlohmann::json& h) { h["observation_size"] = "45"; }, "observation_size \"45\" is not an integer"},
      {[](nlohmann::json& h) { h["action_size"] = 0; }, "action_size 0 is not positive"},
      {[](nlohmann::json& h) { h["iteration"] = -3; }, "iteration -3 is negative"},
      {[](nlohmann::json& h) { h["discriminator_states"] = 1; }, "discriminator_states 1 is outside [2, 600]"},
      {[](nlohmann::json& h) { h["discriminator_states"] = 1000000; }, "discriminator_states 1000000 is outside [2, 600]"},
      {[](nlohmann::json& h) { h["observation_size"] = 1000000000; }, "observation_size 1000000000 is over 100000"},
      {[](nlohmann::json& h) { h["method"] = "fish"; }, "method \"fish\" is not csi, baseline-i"},
      {[](nlohmann::json& h) { h["label_names"] = nlohmann::json::array(); }, "label_names is empty"},
      {[](nlohmann::json& h) { h["label_names"] = {"Trot", 7}; }, "label_names holds 7"},
      {[](nlohmann::json& h) { h["state_layout"][1]["offset"] = 2; }, "state_layout segment"},
      {[](nlohmann::json& h) { h["state_layout"][0]["size"] = -1; }, "state_layout segment"},
      {[](nlohmann::json& h) { h["state_layout"] = nlohmann::json::array(); }, "state_layout is empty"},
      {[](nlohmann::json& h) { h["method"] = "calm"; }, "a calm checkpoint without latent_size"},
      {[](nlohmann::json& h) { h["format_version"] = 0; }, "format_version 0 is older than this build reads (1)"},
      {[](nlohmann::json& h) { h["format_version"] = 2; }, "format_version 2 is newer than this build reads (1)"},
  };
  for (const auto& [damage, message] : damages) {
    nlohmann::json header = Good();
    damage(header);
    const std::string refusal = Refusal(header);
    EXPECT_NE(refusal.find("run/checkpoint_50.pt.json: "), std::string::npos) << refusal;
    EXPECT_NE(refusal.find(message), std::string::npos) << "wanted '" << message << "', got '" << refusal << "'";
  }
}

// The compatibility rule: a version this build does not read names both versions and the command
// that retrains the checkpoint, its recorded `retrain` when it has one.
TEST(CheckpointHeader, AVersionOutsideTheReadOnesNamesBothAndTheRetrainCommand) {
  for (const int version : {kOldestCheckpointVersion - 1, kCheckpointVersion + 1}) {
    nlohmann::json header = Good();
    header["format_version"] = version;
    header["retrain"] = "make models-aliengo_gaits";
    try {
      ValidateCheckpointHeader(header, "models/aliengo_gaits/model.pt.json");
      ADD_FAILURE() << "version " << version << " passed";
    } catch (const core::FormatError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("format_version " + std::to_string(version)), std::string::npos) << what;
      EXPECT_NE(what.find("(" + std::to_string(kCheckpointVersion) + ")"), std::string::npos) << what;
      EXPECT_NE(e.hint().find("make models-aliengo_gaits"), std::string::npos) << e.hint();
    }
    header.erase("retrain");
    try {
      ValidateCheckpointHeader(header, "run/checkpoint_50.pt.json");
      ADD_FAILURE() << "version " << version << " passed";
    } catch (const core::FormatError& e) {
      EXPECT_NE(e.hint().find("producer"), std::string::npos) << e.hint();
    }
  }
}

// The sidecar alone, as csi-command reads it: a missing file or sidecar is an input error
// (exit 3), a broken, foreign or too-new sidecar a format error (exit 4).
TEST(CheckpointHeader, MissingBrokenForeignAndNewerSidecarsAreRefused) {
  const std::string path = (std::filesystem::temp_directory_path() / "csi_read_header_test.pt").string();
  core::WriteFileAtomically(path, "weights");
  EXPECT_THROW(ReadCheckpointHeader(path + ".none"), core::InputError);
  EXPECT_THROW(ReadCheckpointHeader(path), core::InputError);  // no sidecar
  core::WriteFileAtomically(path + ".json", Good().dump());
  EXPECT_EQ(ReadCheckpointHeader(path)["label_names"][0], "Trot");
  nlohmann::json newer = Good(), foreign = Good();
  newer["format_version"] = 2;
  foreign["format"] = "dataset";
  for (const std::string& text : {std::string("{not json"), std::string("[1, 2]"), foreign.dump(), newer.dump()}) {
    core::WriteFileAtomically(path + ".json", text);
    EXPECT_THROW(ReadCheckpointHeader(path), core::FormatError) << text;
  }
  for (const std::string& p : {path, path + ".json"}) std::remove(p.c_str());
}

TEST(CheckpointHeader, EveryKeyIsDocumentedInTheReadme) {
  const std::string readme = core::ReadFile(csi::testing::SourcePath("lib/formats/README.md"));
  const std::string heading = "## checkpoint (format_version " + std::to_string(kCheckpointVersion) + ")";
  EXPECT_NE(readme.find(heading), std::string::npos) << "missing heading: " << heading;
  for (const HeaderKey& key : CheckpointHeaderKeys()) {
    const std::string row = "| `" + key.name + "` | " + key.type + " | " + (key.required ? "yes" : "no") + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "README row missing: " << row;
  }
}

}  // namespace
}  // namespace csi::formats
