// The checkpoint's JSON sidecar (checkpoint_N.pt.json beside the libtorch archive): its format
// name and version, its key table (mirrored in lib/formats/README.md, a test checks that the two
// agree) and the one check every reader makes (ReadCheckpointHeader, so csi-rollout,
// csi-command, csi-export, csi-train --resume; and csi-inspect --validate). No libtorch here:
// csi-command reads a checkpoint's header before it decides to load the weights. The training state's
// name and version sit here too, beside the checkpoint they complete.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace csi::formats {

inline constexpr const char* kCheckpointFormat = "checkpoint";
inline constexpr int kCheckpointVersion = 1;  // the newest this build reads and writes
// The oldest this build reads: a change to the layout that old readers cannot follow raises
// kCheckpointVersion, and one that this reader no longer follows raises this too.
inline constexpr int kOldestCheckpointVersion = 1;
inline constexpr const char* kTrainStateFormat = "train_state";
inline constexpr int kTrainStateVersion = 1;

struct HeaderKey {
  std::string name;
  std::string type;  // as the README's table says it: integer, string, object, ...
  bool required;     // false: older checkpoints lack it and readers take the default
  std::string description;
};
const std::vector<HeaderKey>& CheckpointHeaderKeys();

// FormatError (exit 4) naming both versions and the command that retrains the checkpoint (its
// `retrain` key, else csi-train with its producer's options) unless its format_version is within
// [kOldestCheckpointVersion, kCheckpointVersion].
void CheckCheckpointVersion(const nlohmann::json& header, const std::string& where);

// FormatError (exit 4) naming `where`, the key and the value it holds: not an object, another
// format, a version outside what this build reads (CheckCheckpointVersion), a required key missing or
// of the wrong type, sizes not positive, labels empty, a state layout whose segments do not
// follow each other, CALM's latent_size / window missing.
void ValidateCheckpointHeader(const nlohmann::json& header, const std::string& where);

// The sidecar (`checkpoint_path` + ".json") of a checkpoint, validated, without the weights:
// InputError (exit 3) when the checkpoint or its sidecar is missing, FormatError (exit 4) when
// the sidecar is not JSON or fails ValidateCheckpointHeader.
nlohmann::json ReadCheckpointHeader(const std::string& checkpoint_path);

}  // namespace csi::formats
