// numpy reads what we write and we read what numpy writes (savez and savez_compressed).
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/atomic_file.h"
#include "formats/artifact.h"
#include "test_util.h"

namespace csi::formats {
namespace {

bool HaveNumpy() {
  std::string python = CSI_PYTHON3;
  return !python.empty() && std::system((python + " -c 'import numpy' 2>/dev/null").c_str()) == 0;
}

int Python(const std::string& script_path) { return std::system((std::string(CSI_PYTHON3) + " " + script_path).c_str()); }

#define SKIP_WITHOUT_NUMPY() \
  if (!HaveNumpy()) GTEST_SKIP() << "python3-numpy not installed (scripts/install-deps.sh installs it); skipping"

TEST(NumpyInterop, NumpyLoadsOurArtifact) {
  SKIP_WITHOUT_NUMPY();
  csi::testing::TempDir dir;
  Artifact a("trajectories");
  a.meta()["robot"] = "h1";
  a.meta()["fps"] = 50;
  a.meta()["state_layout"] = {{{"name", "h"}, {"offset", 0}, {"size", 2}}};
  a.meta()["label_names"] = {"walk", "stand"};
  std::vector<float> states(2 * 3 * 2);
  for (size_t i = 0; i < states.size(); ++i) states[i] = 0.5f * i;
  a.Set("states", Array::From<float>({2, 3, 2}, states));
  a.Set("labels", Array::From<int32_t>({2, 3}, {0, 0, 0, 1, 1, 1}));
  a.Set("terminated", Array::From<bool>({2, 3}, {false, false, true, false, false, false}));
  a.Set("seeds", Array::From<uint64_t>({2}, {7, 18446744073709551615ull}));
  for (bool compress : {false, true}) {
    WriteArtifact(dir / "t.npz", a, compress);
    core::WriteFileAtomically(dir / "check.py", R"(
import json, sys, numpy as np
z = np.load(sys.argv[1] if len(sys.argv) > 1 else ')" + (dir / "t.npz") + R"(')
assert z['states'].dtype == np.float32 and z['states'].shape == (2, 3, 2), z['states'].shape
assert np.allclose(z['states'].ravel(), 0.5 * np.arange(12))
assert z['labels'].dtype == np.int32 and z['labels'][1, 2] == 1
assert z['terminated'].dtype == np.bool_ and z['terminated'][0, 2] and not z['terminated'][0, 1]
assert z['seeds'].dtype == np.uint64 and z['seeds'][1] == 2**64 - 1
meta = json.loads(z['meta.json'])
assert meta['format'] == 'trajectories' and meta['format_version'] == 1
assert meta['fields']['states']['shape'] == [2, 3, 2]
)");
    EXPECT_EQ(Python(dir / "check.py"), 0) << "compress=" << compress;
  }
}

TEST(NumpyInterop, WeReadSavezAndSavezCompressed) {
  SKIP_WITHOUT_NUMPY();
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "make.py", R"(
import numpy as np
d = ')" + dir.path() + R"('
a = np.arange(12, dtype=np.float64).reshape(3, 4)
f = np.asfortranarray(np.arange(6, dtype=np.int32).reshape(2, 3))
b = np.array([1, 2, 3], dtype='>i8')
m = np.array([True, False])
np.savez(d + '/plain.npz', a=a, f=f, b=b, m=m)
np.savez_compressed(d + '/compressed.npz', a=a, f=f, b=b, m=m, scalar=np.float32(2.5))
)");
  ASSERT_EQ(Python(dir / "make.py"), 0);
  for (const char* name : {"plain.npz", "compressed.npz"}) {
    Artifact z = ReadNpz(dir / name);
    EXPECT_TRUE(z.meta().empty());
    std::vector<double> a = z.Get("a").Values<double>();
    ASSERT_EQ(a.size(), 12u);
    EXPECT_EQ(a[5], 5.0);
    EXPECT_EQ(z.Get("f").Values<int32_t>(), (std::vector<int32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(z.Get("b").Values<int64_t>(), (std::vector<int64_t>{1, 2, 3}));
    EXPECT_EQ(z.Get("m").AsDoubles(), (std::vector<double>{1, 0}));
  }
  Artifact c = ReadNpz(dir / "compressed.npz");
  EXPECT_EQ(c.Get("scalar").shape.size(), 0u);
  EXPECT_EQ(c.Get("scalar").Values<float>()[0], 2.5f);
}

}  // namespace
}  // namespace csi::formats
