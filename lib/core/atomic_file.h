// Files appear complete or not at all: write `path.tmp`, fsync, rename onto `path`.
#pragma once

#include <string>
#include <string_view>

namespace csi::core {

// Owns `path.tmp` while it is written; the destructor removes it unless Commit() ran,
// so a failed or interrupted stage leaves no partial output and never touches `path`.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& tmp_path() const { return tmp_path_; }
  // Appends bytes to the temporary file (opened on first write).
  void Write(std::string_view bytes);
  // Flushes, fsyncs and renames the temporary file onto the final path.
  void Commit();

 private:
  std::string path_;
  std::string tmp_path_;
  int fd_ = -1;
  bool committed_ = false;
};

void WriteFileAtomically(const std::string& path, std::string_view bytes);
// Reads a whole file; throws InputError (exit 3) when it is missing or unreadable.
// The most a non-regular input (a pipe, a shell's <(...)) may hold; past it ReadFile refuses it
// as a device that never ends (InputError, exit 3).
constexpr size_t kMaxStreamBytes = size_t{64} << 20;
std::string ReadFile(const std::string& path);
bool FileExists(const std::string& path);

}  // namespace csi::core
