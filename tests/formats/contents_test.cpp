// Damaged artifacts whose layout is right but whose values are not: each must be refused by
// ValidateArtifact (and so by csi-inspect --validate and every reader) with the value named,
// before a tool indexes with it. The damages are the ones a mutation probe found crashing tools.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "formats/artifact.h"

namespace csi::formats {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void SetFrames(Artifact& a, int64_t frames) {
  a.meta()["fps"] = 30;
  a.meta()["robot"] = "toy";
  a.meta()["joint_names"] = {"hip"};
  a.meta()["ee_names"] = {"foot"};
  a.meta()["foot_names"] = {"foot"};
  std::vector<double> quat;
  for (int64_t f = 0; f < frames; ++f) quat.insert(quat.end(), {0, 0, 0, 1});
  a.Set("root_pos", Array::From<double>({frames, 3}, std::vector<double>(frames * 3, 0.5)));
  a.Set("root_quat", Array::From<double>({frames, 4}, quat));
  a.Set("joint_pos", Array::From<double>({frames, 1}, std::vector<double>(frames, 0.1)));
  a.Set("joint_vel", Array::From<double>({frames, 1}, std::vector<double>(frames, 0.0)));
  a.Set("root_lin_vel", Array::From<double>({frames, 3}, std::vector<double>(frames * 3, 0.0)));
  a.Set("root_ang_vel", Array::From<double>({frames, 3}, std::vector<double>(frames * 3, 0.0)));
  a.Set("ee_pos", Array::From<double>({frames, 1, 3}, std::vector<double>(frames * 3, 0.0)));
  a.Set("foot_contact", Array::From<bool>({frames, 1}, std::vector<bool>(frames, true)));
}

// Six frames: clip 0 (frames 0-2) is "Walk", clip 1 (frames 3-5) is "Stand".
Artifact SampleDataset() {
  Artifact a("dataset");
  SetFrames(a, 6);
  a.meta()["labels"] = {{{"name", "Walk"}, {"captions", {"walk"}}}, {{"name", "Stand"}, {"captions", {"stand"}}}};
  a.meta()["clips"] = {{{"name", "walk"}, {"source", "walk.npz"}}, {{"name", "stand"}, {"source", "stand.npz"}}};
  a.Set("clip_start", Array::From<int64_t>({2}, {0, 3}));
  a.Set("clip_length", Array::From<int64_t>({2}, {3, 3}));
  a.Set("clip_label", Array::From<int32_t>({2}, {0, 1}));
  a.Set("clip_loop", Array::From<bool>({2}, {true, false}));
  return a;
}

// Two trajectories of three steps in a 2-column state.
Artifact SampleTrajectories() {
  Artifact a("trajectories");
  a.meta()["robot"] = "toy";
  a.meta()["fps"] = 50;
  a.meta()["state_layout"] = {{{"name", "h"}, {"offset", 0}, {"size", 1}}, {{"name", "q"}, {"offset", 1}, {"size", 1}}};
  a.meta()["label_names"] = {"Walk", "Stand"};
  a.Set("states", Array::From<float>({2, 3, 2}, std::vector<float>(12, 0.5f)));
  a.Set("labels", Array::From<int32_t>({2, 3}, {0, 0, 0, 1, 1, 1}));
  a.Set("terminated", Array::From<bool>({2, 3}, std::vector<bool>(6, false)));
  a.Set("seeds", Array::From<uint64_t>({2}, {1, 2}));
  return a;
}

struct Damage {
  const char* what;
  std::function<Artifact()> make;
  const char* message;  // a part of the first problem
};

void ExpectRefused(const Damage& damage) {
  const std::vector<std::string> problems = ValidateArtifact(damage.make());
  ASSERT_FALSE(problems.empty()) << damage.what << " was accepted";
  EXPECT_NE(problems.front().find(damage.message), std::string::npos)
      << damage.what << ": '" << problems.front() << "' does not say '" << damage.message << "'";
}

Artifact Edit(Artifact a, const std::function<void(Artifact&)>& edit) {
  edit(a);
  return a;
}

TEST(Contents, SamplesAreValid) {
  EXPECT_TRUE(ValidateArtifact(SampleDataset()).empty());
  EXPECT_TRUE(ValidateArtifact(SampleTrajectories()).empty());
}

TEST(Contents, DatasetIndicesOutsideTheirArraysAreRefused) {
  auto dataset = [](const std::function<void(Artifact&)>& edit) {
    return [edit] { return Edit(SampleDataset(), edit); };
  };
  const std::vector<Damage> damages = {
      {"negative clip_start", dataset([](Artifact& a) { a.Set("clip_start", Array::From<int64_t>({2}, {-4, 3})); }),
       "clip 0 clip_start -4 is outside the 6 frames"},
      {"clip beyond the frames", dataset([](Artifact& a) { a.Set("clip_length", Array::From<int64_t>({2}, {3, 9})); }),
       "clip 1 clip_length 9 from frame 3 does not fit the 6 frames"},
      {"one-frame clip", dataset([](Artifact& a) { a.Set("clip_length", Array::From<int64_t>({2}, {1, 3})); }),
       "clip 0 clip_length 1"},
      {"clip_label out of range", dataset([](Artifact& a) { a.Set("clip_label", Array::From<int32_t>({2}, {0, 7})); }),
       "clip 1 clip_label 7 is outside the 2 labels"},
      {"negative clip_label", dataset([](Artifact& a) { a.Set("clip_label", Array::From<int32_t>({2}, {-1, 1})); }),
       "clip 0 clip_label -1"},
      {"no labels", dataset([](Artifact& a) { a.meta()["labels"] = nlohmann::json::array(); }), "meta labels is []"},
      {"labels not a list", dataset([](Artifact& a) { a.meta()["labels"] = 3; }), "meta labels is 3"},
      {"a label without a name", dataset([](Artifact& a) { a.meta()["labels"][1] = {{"captions", {"x"}}}; }),
       "meta labels[1]"},
      {"no clips in meta", dataset([](Artifact& a) { a.meta()["clips"] = nlohmann::json::array(); }),
       "meta clips is [], expected a list of 2"},
      {"a label with no clip", dataset([](Artifact& a) { a.Set("clip_label", Array::From<int32_t>({2}, {0, 0})); }),
       "label 1 'Stand' has no clip"},
      {"no clip at all",
       dataset([](Artifact& a) {
         a.Set("clip_start", Array::From<int64_t>({0}, {}));
         a.Set("clip_length", Array::From<int64_t>({0}, {}));
         a.Set("clip_label", Array::From<int32_t>({0}, {}));
         a.Set("clip_loop", Array::From<bool>({0}, {}));
         a.meta()["clips"] = nlohmann::json::array();
       }),
       "holds no clip"},
  };
  for (const Damage& damage : damages) ExpectRefused(damage);
}

TEST(Contents, NonFiniteOrUnphysicalFramesAreRefused) {
  auto dataset = [](const std::function<void(Artifact&)>& edit) {
    return [edit] { return Edit(SampleDataset(), edit); };
  };
  const std::vector<Damage> damages = {
      {"NaN joint position",
       dataset([](Artifact& a) { a.Set("joint_pos", Array::From<double>({6, 1}, {0, 0, 0, kNan, 0, 0})); }),
       "field 'joint_pos' holds nan at [3, 0]"},
      {"infinite root position", dataset([](Artifact& a) {
         std::vector<double> p(18, 0.5);
         p[5] = INFINITY;
         a.Set("root_pos", Array::From<double>({6, 3}, p));
       }),
       "field 'root_pos' holds inf at [1, 2]"},
      {"zero quaternion", dataset([](Artifact& a) { a.Set("root_quat", Array::From<double>({6, 4}, std::vector<double>(24, 0.0))); }),
       "field 'root_quat' row 0 has norm 0"},
      {"fps 0", dataset([](Artifact& a) { a.meta()["fps"] = 0; }), "meta fps is 0"},
      {"fps null", dataset([](Artifact& a) { a.meta()["fps"] = nullptr; }), "meta fps is null"},
      {"fps a string", dataset([](Artifact& a) { a.meta()["fps"] = "30"; }), "meta fps is \"30\""},
      {"fps 1e9", dataset([](Artifact& a) { a.meta()["fps"] = 1e9; }), "meta fps is 1000000000"},
      {"joint names not strings", dataset([](Artifact& a) { a.meta()["joint_names"] = {7}; }),
       "meta joint_names[0] is 7"},
      {"robot not a string", dataset([](Artifact& a) { a.meta()["robot"] = 1; }), "meta robot is 1"},
  };
  for (const Damage& damage : damages) ExpectRefused(damage);
}

TEST(Contents, TrajectoryValuesOutsideTheirTablesAreRefused) {
  auto rollout = [](const std::function<void(Artifact&)>& edit) {
    return [edit] { return Edit(SampleTrajectories(), edit); };
  };
  const std::vector<Damage> damages = {
      {"NaN state", rollout([](Artifact& a) {
         std::vector<float> s(12, 0.5f);
         s[9] = NAN;
         a.Set("states", Array::From<float>({2, 3, 2}, s));
       }),
       "field 'states' holds nan at [1, 1, 1]"},
      {"label out of range", rollout([](Artifact& a) { a.Set("labels", Array::From<int32_t>({2, 3}, {0, 0, 0, 1, 2, 1})); }),
       "field 'labels' holds 2 at trajectory 1, step 1, outside the 2 label_names"},
      {"negative label", rollout([](Artifact& a) { a.Set("labels", Array::From<int32_t>({2, 3}, {0, -3, 0, 1, 1, 1})); }),
       "field 'labels' holds -3 at trajectory 0, step 1"},
      {"no label names", rollout([](Artifact& a) { a.meta()["label_names"] = nlohmann::json::array(); }),
       "meta label_names is empty"},
      {"layout beyond the state",
       rollout([](Artifact& a) { a.meta()["state_layout"][1] = {{"name", "q"}, {"offset", 1}, {"size", 5}}; }),
       "meta state_layout[1]"},
      {"no trajectory", rollout([](Artifact& a) {
         a.Set("states", Array::From<float>({0, 3, 2}, {}));
         a.Set("labels", Array::From<int32_t>({0, 3}, {}));
         a.Set("terminated", Array::From<bool>({0, 3}, {}));
         a.Set("seeds", Array::From<uint64_t>({0}, {}));
       }),
       "at least one trajectory"},
      {"fps negative", rollout([](Artifact& a) { a.meta()["fps"] = -50; }), "meta fps is -50"},
  };
  for (const Damage& damage : damages) ExpectRefused(damage);
}

}  // namespace
}  // namespace csi::formats
