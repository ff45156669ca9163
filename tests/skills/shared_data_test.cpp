// A small real dataset from the shared CMU clips, captions suggested by the CMU index.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::skills {
namespace {

TEST(LabelSharedData, SmallCmuDatasetOnH1) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  csi::testing::TempDir dir;
  std::string maps = csi::testing::SourcePath("data/maps/");
  core::WriteFileAtomically(dir / "cmu.yaml", "robot: " + csi::testing::SourcePath("data/robots/h1/h1.yaml") +
                                                  "\nfps: 50\nclips:\n"
                                                  "  - {source: '{data_dir}/bvh_cgspeed_subject131/131_01.bvh', map: " +
                                                  maps + "cmu_cgspeed_bvh_h1.yaml, start: 2.0, end: 5.0, label: Walk}\n"
                                                  "  - {source: '{data_dir}/bvh_cgspeed_subject131/131_03.bvh', map: " +
                                                  maps + "cmu_cgspeed_bvh_h1.yaml, label: Hop}\n"
                                                  "  - {source: '{data_dir}/asf_amc/02_01.amc', map: " + maps +
                                                  "cmu_asf_h1.yaml, label: Walk}\n");
  Options options;
  options.manifest = dir / "cmu.yaml";
  options.output = dir / "cmu.npz";
  options.data_dir = csi::testing::SharedData("mocap/cmu");
  options.suggest_captions = csi::testing::SharedData("cmu_index.csv");
  formats::Artifact d = BuildDataset(options);
  const auto& labels = d.meta()["labels"];
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0]["name"], "Walk");
  EXPECT_EQ(labels[0]["clips"], 2);
  EXPECT_EQ(labels[1]["name"], "Hop");
  // Captions come from the CMU index (131_01 "start walk stop"-like descriptions).
  std::string walk_caption = labels[0]["captions"][0];
  std::string hop_caption = labels[1]["captions"][0];
  std::printf("  captions: Walk \"%s\", Hop \"%s\"; %lld frames\n", walk_caption.c_str(), hop_caption.c_str(),
              static_cast<long long>(d.Get("root_pos").shape[0]));
  EXPECT_NE(walk_caption, "Walk");
  for (char& c : hop_caption) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_NE(hop_caption.find("hop"), std::string::npos);
  EXPECT_NEAR(labels[0]["duration_s"].get<double>(), 3.0 + 2.84, 0.05);
  EXPECT_TRUE(formats::ValidateArtifact(d).empty());
  formats::WriteArtifact(options.output, d);
  EXPECT_EQ(formats::ReadArtifact(options.output, "dataset").Get("clip_label").Values<int32_t>(),
            (std::vector<int32_t>{0, 1, 0}));
}

}  // namespace
}  // namespace csi::skills
