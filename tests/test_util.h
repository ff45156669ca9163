// Helpers shared by the tests: temporary directories and source-tree paths.
#pragma once

#include <filesystem>
#include <string>

namespace csi::testing {

inline std::string SourcePath(const std::string& relative) { return std::string(CSI_SOURCE_DIR) + "/" + relative; }
inline std::string SharedData(const std::string& relative) { return std::string(CSI_SHARED_DATA) + "/" + relative; }
inline bool HaveSharedData() { return std::filesystem::is_directory(CSI_SHARED_DATA); }

// A fresh directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "csi_test_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace csi::testing

#define CSI_SKIP_WITHOUT_SHARED_DATA()                                                         \
  if (!csi::testing::HaveSharedData()) {                                                       \
    GTEST_SKIP() << "third-party data not found at " << CSI_SHARED_DATA << "; skipping"; \
  }
