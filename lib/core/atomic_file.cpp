#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace csi::core {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_path_(path_ + ".tmp") {}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(tmp_path_.c_str());
}

void AtomicFile::Write(std::string_view bytes) {
  if (fd_ < 0) {
    fd_ = ::open(tmp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw FailureError("cannot create '" + tmp_path_ + "': " + std::strerror(errno),
                         "check that the output directory exists and is writable");
    }
  }
  const char* data = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FailureError("cannot write '" + tmp_path_ + "': " + std::strerror(errno), "is the disk full?");
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
}

void AtomicFile::Commit() {
  if (fd_ < 0) Write("");  // an empty artifact is still a file
  if (::fsync(fd_) != 0 || ::close(fd_) != 0) {
    fd_ = -1;
    throw FailureError("cannot flush '" + tmp_path_ + "': " + std::strerror(errno));
  }
  fd_ = -1;
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    throw FailureError("cannot rename '" + tmp_path_ + "' to '" + path_ + "': " + std::strerror(errno));
  }
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.Write(bytes);
  file.Commit();
}

bool FileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string ReadFile(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    throw InputError("no such file: '" + path + "'", "check the path (relative paths start at the working directory)");
  }
  if (S_ISDIR(st.st_mode)) throw InputError("'" + path + "' is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "': " + std::strerror(errno), "check the file's permissions");
  if (S_ISREG(st.st_mode)) {
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  }
  // A pipe (a shell's <(...)) is read as far as kMaxStreamBytes; a device that never ends
  // (/dev/zero read 3 GB before anything failed) is refused there.
  std::string bytes(kMaxStreamBytes + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<size_t>(in.gcount()));
  if (bytes.size() > kMaxStreamBytes) {
    throw InputError("'" + path + "' is not a regular file and goes on past " + std::to_string(kMaxStreamBytes >> 20) +
                         " MiB (a device?)",
                     "give the path of a file");
  }
  return bytes;
}

}  // namespace csi::core
