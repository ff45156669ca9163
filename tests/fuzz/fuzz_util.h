// Shared by the fuzz targets: each target feeds one input to the function a tool calls and
// accepts exactly two outcomes, a result or a csi error (core::Error: a one-line message, a
// documented exit code). Anything else (a raw library exception, a crash, a hang, an
// allocation past the limit) is a finding. The same sources build twice: with libFuzzer and
// the sanitizers (make fuzz), and with replay_main.cpp into the ordinary test suite, which
// replays the kept corpus (tests/fuzz/corpus/TARGET/) without clang.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace csi::fuzz {

// $TMPDIR (else /tmp) / PREFIX + this process's id: one per process, so that parallel fuzzing
// jobs do not share their inputs.
inline std::string ProcessTempPath(const std::string& prefix) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/" + prefix + std::to_string(::getpid());
}

// The input as a file with `extension` (the readers dispatch on it and open paths), one per
// process so that parallel fuzzing jobs do not share it.
inline std::string AsFile(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = ProcessTempPath("csi_fuzz_") + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
  return path;
}
inline std::string AsFile(const std::string& content, const std::string& extension) {
  return AsFile(reinterpret_cast<const uint8_t*>(content.data()), content.size(), extension);
}

// The input cut at its first `parts - 1` NUL bytes, for readers of several files (ASF + AMC,
// a tokenizer's vocabulary + merges, a WordNet index + data); missing parts are empty.
inline std::vector<std::string> SplitAtNul(const uint8_t* data, size_t size, size_t parts) {
  std::vector<std::string> out;
  const std::string text(reinterpret_cast<const char*>(data), size);
  size_t begin = 0;
  while (out.size() + 1 < parts) {
    const size_t nul = text.find('\0', begin);
    if (nul == std::string::npos) break;
    out.push_back(text.substr(begin, nul - begin));
    begin = nul + 1;
  }
  out.push_back(begin <= text.size() ? text.substr(begin) : "");
  out.resize(parts);
  return out;
}

// A directory of this process's own holding exactly `files` (name, content): what an earlier
// input left there is removed first.
inline std::string AsDirectory(const std::vector<std::pair<std::string, std::string>>& files) {
  const std::string dir = ProcessTempPath("csi_fuzz_dir_");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const auto& [name, content] : files) {
    std::ofstream(dir + "/" + name, std::ios::binary | std::ios::trunc).write(content.data(), content.size());
  }
  return dir;
}

// Runs `read`; a csi error is the expected refusal of bad input, any other exception aborts
// (libFuzzer keeps the input) with what it said.
template <typename Read>
void Expect(Read&& read) {
  try {
    read();
  } catch (const core::Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: not a csi error: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "finding: a non-standard exception\n");
    std::abort();
  }
}

}  // namespace csi::fuzz
