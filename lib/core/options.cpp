#include "core/options.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <sstream>

#include "core/error.h"
#include "core/version.h"
#include "core/yaml_util.h"

namespace csi::core {
namespace {

nlohmann::json TypedValue(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  if (text.empty()) return text;
  char* end = nullptr;
  long long as_int = std::strtoll(text.c_str(), &end, 10);
  if (*end == '\0') return as_int;
  double as_real = std::strtod(text.c_str(), &end);
  if (*end == '\0') return as_real;
  return text;
}

// A list option's captured default as CLI11 writes it ("[0,3]", "0" for one value, "" or "[]").
nlohmann::json ListDefault(std::string text) {
  nlohmann::json list = nlohmann::json::array();
  if (!text.empty() && text.front() == '[' && text.back() == ']') text = text.substr(1, text.size() - 2);
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    if (!item.empty()) list.push_back(TypedValue(item));
  }
  return list;
}

std::string ScalarText(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) {
    throw UsageError("config key '" + key + "' must be a scalar or a list of scalars",
                     "config files are flat maps of option names to values");
  }
  return node.Scalar();
}

nlohmann::json& InvocationStorage() {
  static nlohmann::json invocation = {
      {"tool", "csi-test"}, {"version", kVersion}, {"git_commit", kGitCommit}, {"options", nlohmann::json::object()}};
  return invocation;
}

}  // namespace

std::string YamlConfig::to_config(const CLI::App* app, bool, bool, std::string) const {
  std::ostringstream out;
  const nlohmann::json resolved = ResolvedOptions(*app);  // items() of a temporary would dangle
  for (const auto& [name, value] : resolved.items()) out << name << ": " << value.dump() << "\n";
  return out.str();
}

std::vector<CLI::ConfigItem> YamlConfig::from_config(std::istream& input) const {
  YAML::Node root;
  try {
    root = YAML::Load(input);
  } catch (const YAML::Exception& e) {
    throw UsageError(std::string("config file is not valid YAML: ") + e.what(), "check indentation and quoting");
  }
  std::vector<CLI::ConfigItem> items;
  if (root.IsNull()) return items;
  if (!root.IsMap()) throw UsageError("config file must be a YAML map of option names to values");
  if (auto repeated = FindRepeatedKey(root)) {
    throw UsageError("config file gives option '" + repeated->first.Scalar() + "' twice (lines " +
                         std::to_string(YamlLine(repeated->second)) + " and " + std::to_string(YamlLine(repeated->first)) + ")",
                     "keep one of them");
  }
  for (const auto& entry : root) {
    CLI::ConfigItem item;
    if (!entry.first.IsScalar()) {
      throw UsageError("config file has a key that is not an option name: " + YAML::Dump(entry.first).substr(0, 80),
                       "config files are flat maps of option names to values");
    }
    item.name = entry.first.Scalar();
    const YAML::Node& value = entry.second;
    if (value.IsSequence()) {
      for (const auto& element : value) item.inputs.push_back(ScalarText(element, item.name));
    } else {
      item.inputs.push_back(ScalarText(value, item.name));
    }
    items.push_back(std::move(item));
  }
  return items;
}

void AddCommonOptions(CLI::App& app, std::string* log_level) {
  app.config_formatter(std::make_shared<YamlConfig>());
  app.set_config("--config", "", "YAML file of option values (command-line values win)");
  app.allow_config_extras(CLI::config_extras_mode::error);
  app.add_option("--log_level", *log_level, "debug, info, warning, error or quiet")->capture_default_str();
}

nlohmann::json ResolvedOptions(const CLI::App& app) {
  nlohmann::json resolved = nlohmann::json::object();
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_lnames().empty() && option->get_single_name().empty()) continue;
    std::string name = option->get_lnames().empty() ? option->get_single_name() : option->get_lnames().front();
    if (name == "help" || name == "config" || name == "log_level") continue;
    if (option->count() > 0) {
      const auto& results = option->results();
      if (option->get_expected_max() == 0) {  // a flag
        resolved[name] = true;
      } else if (results.size() == 1 && option->get_expected_max() <= 1) {
        resolved[name] = TypedValue(results.front());
      } else {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& r : results) list.push_back(TypedValue(r));
        resolved[name] = list;
      }
    } else if (option->get_expected_max() == 0) {
      resolved[name] = false;
    } else if (option->get_expected_max() > 1) {
      resolved[name] = ListDefault(option->get_default_str());  // a list option not given: its default
    } else {
      resolved[name] = TypedValue(option->get_default_str());
    }
  }
  return resolved;
}

CLI::Option* AddThreadsOption(CLI::App& app, int* threads, const std::string& what) {
  return app.add_option("--threads", *threads, what);
}

CLI::Option* AddSeedOption(CLI::App& app, uint64_t* seed) { return app.add_option("--seed", *seed, "random seed"); }

CLI::Option* AddPackagePathOption(CLI::App& app, std::vector<std::string>* package_paths) {
  return app.add_option("--package_path", *package_paths,
                        "directories holding packages for package:// URIs (ROS_PACKAGE_PATH is searched too)");
}

void SetInvocation(const std::string& tool, const nlohmann::json& options) {
  InvocationStorage()["tool"] = tool;
  InvocationStorage()["options"] = options;
}

const nlohmann::json& Invocation() { return InvocationStorage(); }

}  // namespace csi::core
