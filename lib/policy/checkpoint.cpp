#include "policy/checkpoint.h"

#include <filesystem>
#include <set>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "core/error.h"
#include "formats/checkpoint_header.h"

namespace csi::policy {
namespace fs = std::filesystem;

void SaveCheckpoint(const std::string& path, const Checkpoint& c) {
  torch::serialize::OutputArchive archive;
  c.model->save(archive);
  // Each further network or optimiser is a sub-archive of its own.
  auto write = [&](const char* name, const auto& saveable) {
    torch::serialize::OutputArchive sub;
    saveable.save(sub);
    archive.write(name, sub);
  };
  write("discriminator", *c.discriminator);
  if (c.motion_encoder) write("motion_encoder", *c.motion_encoder);
  archive.write("obs_mean", c.observations.mean);
  archive.write("obs_var", c.observations.var);
  archive.write("state_mean", c.states.mean);
  archive.write("state_var", c.states.var);
  // Sample counts: without them a resumed normaliser would weigh its first batch as everything.
  archive.write("obs_count", torch::tensor(c.observations.count, torch::kDouble));
  archive.write("state_count", torch::tensor(c.states.count, torch::kDouble));
  if (c.policy_optimizer) write("policy_optimizer", *c.policy_optimizer);
  if (c.discriminator_optimizer) write("discriminator_optimizer", *c.discriminator_optimizer);
  archive.save_to(path + ".tmp");
  fs::rename(path + ".tmp", path);
  core::WriteFileAtomically(path + ".json", c.header.dump(2) + "\n");
}

void CheckObservationSize(const nlohmann::json& header, int64_t observation_size, const std::string& path) {
  const int64_t saved = header.value("observation_size", int64_t{-1});
  if (saved == observation_size) return;
  const bool older = saved == observation_size - 3;
  throw core::FormatError(path + ": its policy observes " + std::to_string(saved) + " values, this build's observation of " +
                              header.value("robot", std::string("the robot")) + " has " + std::to_string(observation_size) +
                              (older ? " (the root angular velocity was added to it)" : ""),
                          older ? "retrain it with this csi-train" : "use the checkpoint with the robot it was trained on");
}

namespace {

// One tensor of a loaded checkpoint: the shape its header implies, every value finite.
void VerifyTensor(const std::string& name, const torch::Tensor& loaded, at::IntArrayRef want, const std::string& path) {
  if (loaded.sizes() != want) {
    std::ostringstream text;
    text << path << ": '" << name << "' has shape " << loaded.sizes() << " where its header's network has " << want;
    throw core::FormatError(text.str(), "the .pt and its .pt.json sidecar are of different runs; keep them together");
  }
  const int64_t bad = loaded.numel() - torch::isfinite(loaded).sum().item<int64_t>();
  if (bad > 0) {
    throw core::FormatError(path + ": '" + name + "' holds " + std::to_string(bad) + " non-finite of " +
                                std::to_string(loaded.numel()) + " values",
                            "the run diverged before this checkpoint; take an earlier one (csi-train keeps every "
                            "--checkpoint_every)");
  }
}

// Every parameter and normaliser of `c` against the freshly built `fresh` networks of its header.
void VerifyLoaded(const Checkpoint& c, const Networks& fresh, int64_t observations, int64_t states,
                  const std::string& path) {
  auto each = [&](const torch::nn::Module& loaded, const torch::nn::Module& built, const std::string& prefix) {
    auto want = built.named_parameters();
    for (const auto& p : loaded.named_parameters()) VerifyTensor(prefix + p.key(), p.value(), want[p.key()].sizes(), path);
  };
  each(*c.model, *fresh.model, "");
  each(*c.discriminator, *fresh.discriminator, "discriminator.");
  if (c.motion_encoder) each(*c.motion_encoder, *fresh.motion_encoder, "motion_encoder.");
  for (const auto& [name, norm, size] : {std::tuple<const char*, const RunningNormalizer*, int64_t>{"obs", &c.observations, observations},
                                         {"state", &c.states, states}}) {
    VerifyTensor(std::string(name) + "_mean", norm->mean, {size}, path);
    VerifyTensor(std::string(name) + "_var", norm->var, {size}, path);
  }
}

}  // namespace

namespace {

// The first non-blank line of a library message.
std::string FirstLine(const std::string& text) {
  size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "no message";
  size_t end = text.find('\n', begin);
  std::string line = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  while (!line.empty() && (line.back() == ':' || line.back() == ' ' || line.back() == '\r')) line.pop_back();
  return line;
}

}  // namespace

Checkpoint LoadCheckpoint(const std::string& path) {
  Checkpoint c;
  c.header = formats::ReadCheckpointHeader(path);
  const int64_t no = c.header["observation_size"];
  int64_t ds = 0;
  for (const auto& segment : c.header["state_layout"]) ds += segment["size"].get<int64_t>();
  Networks networks = BuildNetworks(c.header);
  c.model = networks.model;
  c.discriminator = networks.discriminator;
  c.motion_encoder = networks.motion_encoder;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    c.model->load(archive);
    torch::serialize::InputArchive disc;
    archive.read("discriminator", disc);
    c.discriminator->load(disc);
    if (c.motion_encoder) {
      torch::serialize::InputArchive encoder;
      archive.read("motion_encoder", encoder);
      c.motion_encoder->load(encoder);
    }
    c.observations = RunningNormalizer(no);
    c.states = RunningNormalizer(ds);
    archive.read("obs_mean", c.observations.mean);
    archive.read("obs_var", c.observations.var);
    archive.read("state_mean", c.states.mean);
    archive.read("state_var", c.states.var);
    torch::Tensor count;
    if (archive.try_read("obs_count", count)) c.observations.count = count.item<double>();
    if (archive.try_read("state_count", count)) c.states.count = count.item<double>();
  } catch (const c10::Error& e) {
    throw core::FormatError(path + ": cannot read the checkpoint archive (" + std::string(e.what_without_backtrace()) + ")",
                            "the file is truncated or from another network shape");
  } catch (const core::Error&) {
    throw;
  } catch (const std::exception& e) {
    // A damaged archive can reach TorchScript's type parser (torch::jit::ErrorReport, not a
    // c10::Error): its message is several lines of source context, the first says what.
    throw core::FormatError(path + ": cannot read the checkpoint archive (" + FirstLine(e.what()) + ")",
                            "the file is damaged: restore it from a copy or retrain");
  }
  VerifyLoaded(c, BuildNetworks(c.header), no, ds, path);
  return c;
}

Networks BuildNetworks(const nlohmann::json& header) {
  const int64_t no = header["observation_size"], na = header["action_size"];
  const int64_t labels = header["label_names"].size();
  int64_t ds = 0;
  for (const auto& segment : header["state_layout"]) ds += segment["size"].get<int64_t>();
  const std::string method = header.value("method", std::string("csi"));
  const int64_t window = header.value("discriminator_states", int64_t{2}) * ds;  // older checkpoints: (s_t, s_t+1)
  if (method == "calm") {
    CalmOptions calm;
    calm.latent = header.value("latent_size", calm.latent);
    calm.window = header.value("window", calm.window);
    return {ActorCritic(no, calm.latent, na, /*one_hot_conditions=*/true, 8, calm.hidden),
            Mlp(window + calm.latent, calm.hidden, 1), MotionEncoder(calm.window * ds, calm)};
  }
  return {ActorCritic(no, labels, na, method == "camp"), Mlp(window + labels, std::vector<int64_t>{512, 256}, 1), nullptr};
}

namespace {

void CopyParameters(const torch::nn::Module& from, torch::nn::Module& to) {
  torch::NoGradGuard no_grad;
  auto source = from.named_parameters();
  for (auto& p : to.named_parameters()) p.value().copy_(source[p.key()]);
  auto buffers = from.named_buffers();
  for (auto& b : to.named_buffers()) b.value().copy_(buffers[b.key()]);
}

std::string ShapeOf(const torch::Tensor& t) {
  std::string shape = "[";
  for (int64_t d = 0; d < t.dim(); ++d) shape += (d ? ", " : "") + std::to_string(t.size(d));
  return shape + "]";
}

// `from`'s parameters into `to`'s, whose labels are `from`'s and possibly more: a tensor of
// `label_inputs` (a first layer whose last inputs are the one-hot label) gets its other columns
// and each old label j's column at new_index[j]; a new label k gets old label start_as[k]'s
// column, or keeps its fresh initialisation where that is -1 (or start_as is short); every
// other tensor is copied as it is.
void CopyParametersGrowingLabels(const torch::nn::Module& from, torch::nn::Module& to,
                                 const std::set<std::string>& label_inputs, const std::vector<int64_t>& new_index,
                                 int64_t labels, const std::vector<int64_t>& start_as) {
  torch::NoGradGuard no_grad;
  const int64_t from_labels = static_cast<int64_t>(new_index.size());
  auto source = from.named_parameters();
  for (auto& p : to.named_parameters()) {
    const torch::Tensor& old = source[p.key()];
    torch::Tensor& now = p.value();
    if (label_inputs.count(p.key()) && old.dim() == 2 && now.dim() == 2 && old.size(0) == now.size(0) &&
        now.size(1) - old.size(1) == labels - from_labels) {
      const int64_t kept = old.size(1) - from_labels;  // the inputs before the labels
      now.slice(1, 0, kept).copy_(old.slice(1, 0, kept));
      for (int64_t j = 0; j < from_labels; ++j) now.select(1, kept + new_index[j]).copy_(old.select(1, kept + j));
      for (size_t k = 0; k < start_as.size(); ++k) {
        if (start_as[k] >= 0) now.select(1, kept + static_cast<int64_t>(k)).copy_(old.select(1, kept + start_as[k]));
      }
    } else if (!label_inputs.count(p.key()) && old.sizes() == now.sizes()) {
      now.copy_(old);
    } else {
      throw core::FormatError("cannot carry " + p.key() + " " + ShapeOf(old) + " into " + ShapeOf(now),
                              "the model's networks differ from this run's by more than its skills");
    }
  }
  auto buffers = from.named_buffers();
  for (auto& b : to.named_buffers()) b.value().copy_(buffers[b.key()]);
}

}  // namespace

void InitialiseFrom(const Checkpoint& from, const std::vector<int64_t>& new_index, int64_t labels, ActorCritic& model,
                    Mlp& discriminator, const std::vector<int64_t>& start_as) {
  // The layers that see the label: the model's, and the discriminator's input (window, label).
  CopyParametersGrowingLabels(*from.model, *model, model->LabelInputParameters(), new_index, labels, start_as);
  CopyParametersGrowingLabels(*from.discriminator, *discriminator, {MlpImpl::kInputWeight}, new_index, labels, start_as);
}

bool RestoreTrainingState(const std::string& path, const Checkpoint& from, ActorCritic& model, Mlp& discriminator,
                          torch::optim::Adam& policy_optimizer, torch::optim::Adam& discriminator_optimizer,
                          MotionEncoder* encoder) {
  CopyParameters(*from.model, *model);
  CopyParameters(*from.discriminator, *discriminator);
  if (encoder && *encoder && from.motion_encoder) CopyParameters(*from.motion_encoder, **encoder);
  torch::serialize::InputArchive archive;
  torch::serialize::InputArchive policy, disc;
  try {
    archive.load_from(path);
    if (!archive.try_read("policy_optimizer", policy) || !archive.try_read("discriminator_optimizer", disc)) return false;
    policy_optimizer.load(policy);
    discriminator_optimizer.load(disc);
  } catch (const c10::Error& e) {
    throw core::FormatError(path + ": cannot read the optimiser states (" + std::string(e.what_without_backtrace()) + ")",
                            "the checkpoint is from another network shape");
  } catch (const std::exception& e) {
    throw core::FormatError(path + ": cannot read the optimiser states (" + FirstLine(e.what()) + ")", "the file is damaged");
  }
  return true;
}

}  // namespace csi::policy
