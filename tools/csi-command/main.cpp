// csi-command: pick skills from free text; with a checkpoint, roll out under spoken commands.
#include "command/command.h"
#include "core/run_tool.h"

int main(int argc, char** argv) {
  csi::command::Options options;
  return csi::core::RunTool(
      argc, argv, {"csi-command", "Language-directed skill control: text -> skill (zero-shot NLI), scripted rollouts"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::command::Run(options); });
}
