#include "rl/train_state.h"

#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "formats/checkpoint_header.h"

namespace csi::rl {
namespace fs = std::filesystem;
using env::EnvSnapshot;
namespace {


// Per env one row of doubles: world_from_root (4x4, row-major), root linear and angular
// velocity, q, qd, previous action.
int64_t EnvRowWidth(int64_t nq) { return 16 + 3 + 3 + 3 * nq; }

torch::Tensor PackEnvs(const std::vector<EnvSnapshot>& envs, torch::Tensor* counters) {
  const int64_t n = static_cast<int64_t>(envs.size());
  const int64_t nq = n ? envs[0].robot.q.size() : 0;
  torch::Tensor rows = torch::zeros({n, EnvRowWidth(nq)}, torch::kDouble);
  *counters = torch::zeros({n, 2}, torch::kLong);
  int64_t* count = counters->data_ptr<int64_t>();
  for (int64_t i = 0; i < n; ++i) {
    const EnvSnapshot& e = envs[i];
    double* r = rows.data_ptr<double>() + i * rows.size(1);
    const Eigen::Matrix4d pose = e.robot.world_from_root.matrix();
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) *r++ = pose(a, b);
    }
    for (int k = 0; k < 3; ++k) *r++ = e.robot.root_lin_vel[k];
    for (int k = 0; k < 3; ++k) *r++ = e.robot.root_ang_vel[k];
    for (const Eigen::VectorXd* v : {&e.robot.q, &e.robot.qd, &e.previous_action}) {
      for (int64_t k = 0; k < nq; ++k) *r++ = (*v)[k];
    }
    count[2 * i] = e.label;
    count[2 * i + 1] = e.steps;
  }
  return rows;
}

std::vector<EnvSnapshot> UnpackEnvs(const torch::Tensor& rows, const torch::Tensor& counters,
                                    const std::vector<std::string>& rngs) {
  const int64_t n = rows.size(0), nq = (rows.size(1) - 22) / 3;
  if (rows.dim() != 2 || rows.scalar_type() != torch::kDouble || rows.size(1) != EnvRowWidth(nq) ||
      counters.sizes() != torch::IntArrayRef{n, 2} || counters.scalar_type() != torch::kLong ||
      static_cast<int64_t>(rngs.size()) != n) {
    throw core::FormatError("environment rows, counters and random streams do not agree");
  }
  const torch::Tensor dense_rows = rows.contiguous(), dense_counters = counters.contiguous();
  const int64_t* count = dense_counters.data_ptr<int64_t>();
  std::vector<EnvSnapshot> envs(n);
  for (int64_t i = 0; i < n; ++i) {
    EnvSnapshot& e = envs[i];
    const double* r = dense_rows.data_ptr<double>() + i * rows.size(1);
    Eigen::Matrix4d pose;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) pose(a, b) = *r++;
    }
    e.robot.world_from_root.matrix() = pose;
    for (int k = 0; k < 3; ++k) e.robot.root_lin_vel[k] = *r++;
    for (int k = 0; k < 3; ++k) e.robot.root_ang_vel[k] = *r++;
    for (Eigen::VectorXd* v : {&e.robot.q, &e.robot.qd, &e.previous_action}) {
      v->resize(nq);
      for (int64_t k = 0; k < nq; ++k) (*v)[k] = *r++;
    }
    e.label = static_cast<int>(count[2 * i]);
    e.steps = static_cast<int>(count[2 * i + 1]);
    e.rng = rngs[i];
  }
  return envs;
}

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string joined;
  for (const std::string& l : lines) joined += l + "\n";
  return joined;
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string ReadString(torch::serialize::InputArchive& archive, const char* key) {
  c10::IValue value;
  archive.read(key, value);
  if (!value.isString()) throw core::FormatError(std::string("entry '") + key + "' is not text");
  return value.toStringRef();
}

torch::Tensor LongTensor(const std::vector<int64_t>& v) { return torch::tensor(v, torch::kLong); }

std::vector<int64_t> LongVector(const torch::Tensor& t) {
  torch::Tensor c = t.to(torch::kLong).contiguous();
  return std::vector<int64_t>(c.data_ptr<int64_t>(), c.data_ptr<int64_t>() + c.numel());
}

}  // namespace

std::string TrainStatePath(const std::string& run_dir, int iteration, int rank, int ranks) {
  std::string path = run_dir + "/checkpoint_" + std::to_string(iteration) + ".state";
  if (ranks > 1) path += ".r" + std::to_string(rank);
  return path + ".pt";
}

void SaveTrainState(const std::string& path, const TrainState& s) {
  torch::serialize::OutputArchive archive;
  nlohmann::json header = s.header;
  header["format"] = formats::kTrainStateFormat;
  header["format_version"] = formats::kTrainStateVersion;
  archive.write("header", c10::IValue(header.dump()));
  torch::Tensor counters;
  archive.write("env_rows", PackEnvs(s.envs, &counters));
  archive.write("env_counters", counters);
  std::vector<std::string> rngs;
  for (const EnvSnapshot& e : s.envs) rngs.push_back(e.rng);
  archive.write("env_rngs", c10::IValue(JoinLines(rngs)));
  torch::Tensor tracking = torch::zeros({static_cast<int64_t>(s.envs.size()), 2}, torch::kDouble);
  for (size_t i = 0; i < s.envs.size(); ++i) {
    tracking[i][0] = s.envs[i].tracked_clip;
    tracking[i][1] = s.envs[i].tracked_time;
  }
  archive.write("env_tracking", tracking);  // (clip, time) of each env's tracked reference
  torch::Tensor starts = torch::zeros({static_cast<int64_t>(s.envs.size()), 2}, torch::kLong);
  for (size_t i = 0; i < s.envs.size(); ++i) {
    starts[i][0] = s.envs[i].start_frame;
    starts[i][1] = s.envs[i].start_label;
  }
  archive.write("episode_starts", starts);  // (reference frame or -1, skill) each env's episode started from
  if (!s.envs.empty() && !s.envs[0].randomization.empty()) {  // domain randomisation's state, a JSON line per env
    std::vector<std::string> lines;
    for (const EnvSnapshot& e : s.envs) lines.push_back(e.randomization);
    archive.write("env_randomization", c10::IValue(JoinLines(lines)));
  }
  archive.write("blow_ups", torch::tensor(static_cast<int64_t>(s.blow_ups), torch::kLong));
  archive.write("generator", s.generator);
  archive.write("default_generator", s.default_generator);
  archive.write("replay", s.replay);  // the filled rows only (not a view of the whole buffer)
  archive.write("replay_labels", s.replay_labels);
  archive.write("replay_next", torch::tensor(s.replay_next, torch::kLong));
  if (s.calm) {
    archive.write("latents", s.calm->latents);
    archive.write("hold", LongTensor(s.calm->hold));
    archive.write("latent_labels", LongTensor(s.calm->labels));
    archive.write("latent_rng", c10::IValue(s.calm->rng));
  }
  if (!s.label_weights.empty()) archive.write("label_weights", torch::tensor(s.label_weights, torch::kDouble));
  if (s.low_style_steps.defined()) archive.write("low_style_steps", s.low_style_steps);
  if (!s.fall_start_rates.empty()) archive.write("fall_start_rates", torch::tensor(s.fall_start_rates, torch::kDouble));
  if (s.history.defined()) {
    archive.write("history", s.history);
    archive.write("history_fresh", s.history_fresh);
  }
  archive.save_to(path + ".tmp");
  fs::rename(path + ".tmp", path);
}

TrainState LoadTrainState(const std::string& path) {
  if (!core::FileExists(path)) throw core::InputError("no such training state: '" + path + "'");
  TrainState s;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    s.header = core::ParseJson(ReadString(archive, "header"), path + ": the header");
    if (s.header.value("format", std::string()) != formats::kTrainStateFormat) throw core::FormatError(path + ": not a training state");
    if (s.header.value("format_version", 0) > formats::kTrainStateVersion) {
      throw core::FormatError(path + ": train_state format_version " + std::to_string(s.header.value("format_version", 0)) +
                                  " is newer than this build reads (" + std::to_string(formats::kTrainStateVersion) + ")",
                              "update csi");
    }
    // Each read into a fresh tensor: InputArchive::read into a defined tensor set_()s its storage
    // and keeps its dtype, so a double array read into a long one came back as the doubles' bit
    // patterns (a resumed --adjust_ratio run drew its skills with weights of ~4.6e18).
    auto read = [&](const char* key) {
      torch::Tensor fresh;
      archive.read(key, fresh);
      return fresh;
    };
    auto try_read = [&](const char* key, torch::Tensor* out) {
      torch::Tensor fresh;
      if (!archive.try_read(key, fresh)) return false;
      *out = fresh;
      return true;
    };
    s.envs = UnpackEnvs(read("env_rows"), read("env_counters"), SplitLines(ReadString(archive, "env_rngs")));
    // A pair of numbers per environment, as a double tensor [N, 2]; false when the key is absent.
    auto try_read_pairs = [&](const char* key, const char* what, torch::Tensor* out) {
      if (!try_read(key, out)) return false;
      *out = out->to(torch::kDouble).contiguous();
      if (out->dim() != 2 || out->size(0) != static_cast<int64_t>(s.envs.size()) || out->size(1) != 2) {
        throw core::FormatError(path + ": " + key + " does not hold (" + what + ") of " + std::to_string(s.envs.size()) +
                                    " environments",
                                "the file is damaged; delete it to resume approximately from the checkpoint alone");
      }
      return true;
    };
    // States from before tracking have none: their environments find their frames anew.
    if (torch::Tensor tracking; try_read_pairs("env_tracking", "clip, time", &tracking)) {
      for (size_t i = 0; i < s.envs.size(); ++i) {
        s.envs[i].tracked_clip = static_cast<int>(tracking[i][0].item<double>());
        s.envs[i].tracked_time = tracking[i][1].item<double>();
      }
    }
    // States from before starts were kept for every run have them for --fall_start_share runs
    // only; without them the running episodes' outcomes go unrecorded.
    if (torch::Tensor starts; try_read_pairs("episode_starts", "frame, skill", &starts)) {
      for (size_t i = 0; i < s.envs.size(); ++i) {
        s.envs[i].start_frame = static_cast<int>(starts[i][0].item<double>());
        s.envs[i].start_label = static_cast<int>(starts[i][1].item<double>());
      }
    }
    if (c10::IValue lines; archive.try_read("env_randomization", lines)) {
      const std::vector<std::string> split = SplitLines(lines.toStringRef());
      if (split.size() != s.envs.size()) {
        throw core::FormatError(path + ": env_randomization holds " + std::to_string(split.size()) + " lines for " +
                                    std::to_string(s.envs.size()) + " environments",
                                "the file is damaged; delete it to resume approximately from the checkpoint alone");
      }
      for (size_t i = 0; i < s.envs.size(); ++i) s.envs[i].randomization = split[i];
    }
    s.blow_ups = static_cast<long>(read("blow_ups").item<int64_t>());
    s.generator = read("generator");
    s.default_generator = read("default_generator");
    s.replay = read("replay");
    s.replay_labels = read("replay_labels");
    s.replay_next = read("replay_next").item<int64_t>();
    if (torch::Tensor latents; try_read("latents", &latents)) {
      s.calm = CalmLatents::Snapshot{latents, LongVector(read("hold")), LongVector(read("latent_labels")),
                                     ReadString(archive, "latent_rng")};
    }
    if (try_read("history", &s.history)) s.history_fresh = read("history_fresh");
    try_read("low_style_steps", &s.low_style_steps);
    if (torch::Tensor rates; try_read("fall_start_rates", &rates)) {
      rates = rates.to(torch::kDouble).contiguous();
      s.fall_start_rates.assign(rates.data_ptr<double>(), rates.data_ptr<double>() + rates.numel());
    }
    torch::Tensor weights;
    if (try_read("label_weights", &weights)) {
      weights = weights.to(torch::kDouble).contiguous();
      s.label_weights.assign(weights.data_ptr<double>(), weights.data_ptr<double>() + weights.numel());
    }
  } catch (const c10::Error& e) {
    throw core::FormatError(path + ": cannot read the training state (" + std::string(e.what_without_backtrace()) + ")",
                            "the file is truncated; delete it to resume approximately from the checkpoint alone");
  }
  return s;
}

}  // namespace csi::rl
