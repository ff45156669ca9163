// Finds and loads libcsi_command_torch.so (lib/command/torch_module.h): the tools sit in bin/,
// the module in lib/csi/ beside it, in the build tree and in an installation alike.
#include <dlfcn.h>

#include <filesystem>

#include "command/torch_module.h"
#include "core/error.h"
#include "core/log.h"

namespace csi::command {
namespace {

constexpr const char* kModuleFile = "libcsi_command_torch.so";
constexpr const char* kHint = "reinstall or rebuild csi (the module is built with csi-command); --text with --backend wordnet needs neither";

std::filesystem::path ModulePath() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw core::FailureError("cannot find csi-command's own path (/proc/self/exe): " + error.message(), kHint);
  return exe.parent_path().parent_path() / "lib" / "csi" / kModuleFile;
}

const TorchModule& Load() {
  const std::filesystem::path path = ModulePath();
  if (!std::filesystem::exists(path)) throw core::FailureError("csi-command's libtorch module '" + path.string() + "' is missing", kHint);
  // RTLD_GLOBAL is not needed: the module's references into lib/core bind to the executable's
  // copies (it exports them), so logging and the interrupt flag are one.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw core::FailureError("cannot load csi-command's libtorch module: " + std::string(dlerror()), kHint);
  using Entry = const TorchModule* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "csi_command_torch_module"));
  if (!entry) throw core::FailureError("'" + path.string() + "' is not csi-command's libtorch module (no csi_command_torch_module)", kHint);
  core::LogDebug("loaded ", path.string());
  return *entry();
}

}  // namespace

const TorchModule& LoadTorchModule() {
  static const TorchModule& module = Load();  // never unloaded: its objects outlive any caller
  return module;
}

}  // namespace csi::command
