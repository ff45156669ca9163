#include "mocap/assimp_import.h"

#include <assimp/config.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/nesting.h"
#include "mocap/bvh_check.h"
#include "mocap/fbx_bounds.h"

namespace csi::mocap {
namespace {

template <typename Key>
size_t KeyBefore(const Key* keys, unsigned count, double time) {
  size_t lo = 0, hi = count;  // first key with mTime > time, minus one
  while (lo < hi) {
    size_t mid = (lo + hi) / 2;
    if (keys[mid].mTime <= time) lo = mid + 1; else hi = mid;
  }
  return lo == 0 ? 0 : lo - 1;
}

aiVector3D SampleVector(const aiVectorKey* keys, unsigned count, double time) {
  size_t a = KeyBefore(keys, count, time);
  if (a + 1 >= count || keys[a + 1].mTime <= keys[a].mTime) return keys[a].mValue;
  double w = std::clamp((time - keys[a].mTime) / (keys[a + 1].mTime - keys[a].mTime), 0.0, 1.0);
  return keys[a].mValue * static_cast<float>(1 - w) + keys[a + 1].mValue * static_cast<float>(w);
}

aiQuaternion SampleRotation(const aiQuatKey* keys, unsigned count, double time) {
  size_t a = KeyBefore(keys, count, time);
  if (a + 1 >= count || keys[a + 1].mTime <= keys[a].mTime) return keys[a].mValue;
  double w = std::clamp((time - keys[a].mTime) / (keys[a + 1].mTime - keys[a].mTime), 0.0, 1.0);
  aiQuaternion out;
  aiQuaternion::Interpolate(out, keys[a].mValue, keys[a + 1].mValue, static_cast<float>(w));
  return out.Normalize();
}

// Local transform of a node at `tick`: its channel where animated, else its rest transform.
Eigen::Matrix4d LocalAt(const aiNode* node, const aiNodeAnim* channel, double tick) {
  aiMatrix4x4 m = node->mTransformation;
  if (channel) {
    aiVector3D rest_scale, rest_position;
    aiQuaternion rest_rotation;
    node->mTransformation.Decompose(rest_scale, rest_rotation, rest_position);
    aiVector3D p = channel->mNumPositionKeys ? SampleVector(channel->mPositionKeys, channel->mNumPositionKeys, tick)
                                             : rest_position;
    aiQuaternion r = channel->mNumRotationKeys ? SampleRotation(channel->mRotationKeys, channel->mNumRotationKeys, tick)
                                               : rest_rotation;
    aiVector3D s = channel->mNumScalingKeys ? SampleVector(channel->mScalingKeys, channel->mNumScalingKeys, tick)
                                            : rest_scale;
    m = aiMatrix4x4(s, r, p);
  }
  Eigen::Matrix4d out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(i, j) = m[i][j];
  return out;
}

// Splits a similarity transform into an isometry and its uniform scale.
Eigen::Isometry3d SplitScale(const Eigen::Matrix4d& m, double* scale, const std::string& where) {
  Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  Eigen::Vector3d norms(a.col(0).norm(), a.col(1).norm(), a.col(2).norm());
  *scale = norms.mean();
  if ((norms.array() - *scale).abs().maxCoeff() > 1e-3 * *scale || *scale <= 0) {
    throw core::FormatError(where + " has a non-uniform scale (" + std::to_string(norms.x()) + ", " +
                            std::to_string(norms.y()) + ", " + std::to_string(norms.z()) + ")",
                            "re-export the clip without scaled bones");
  }
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = Eigen::Quaterniond(a / *scale).normalized().toRotationMatrix();
  iso.translation() = m.topRightCorner<3, 1>();
  return iso;
}

bool PositionMoves(const aiNodeAnim* channel) {
  for (unsigned k = 1; k < channel->mNumPositionKeys; ++k) {
    if ((channel->mPositionKeys[k].mValue - channel->mPositionKeys[0].mValue).Length() > 1e-6) return true;
  }
  return false;
}

const aiNode* FindRoot(const aiNode* node, const std::map<std::string, const aiNodeAnim*>& channels) {
  auto it = channels.find(node->mName.C_Str());
  if (it != channels.end() && PositionMoves(it->second)) return node;
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    if (const aiNode* found = FindRoot(node->mChildren[c], channels)) return found;
  return nullptr;
}

const aiNode* FirstAnimated(const aiNode* node, const std::map<std::string, const aiNodeAnim*>& channels) {
  if (channels.count(node->mName.C_Str()) && node->mNumChildren > 0) return node;
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    if (const aiNode* found = FirstAnimated(node->mChildren[c], channels)) return found;
  return nullptr;
}

}  // namespace

Clip ImportWithAssimp(const std::string& path) {
  if (!core::FileExists(path)) throw core::InputError("no such file: '" + path + "'");
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".fbx") CheckFbxBounds(core::ReadFile(path), path);  // before assimp believes its sizes
  if (extension == ".bvh") {
    const std::string text = core::ReadFile(path);
    if (const int depth = core::BracketDepth(text, '{', '}'); depth > core::kMaxTextNesting) {
      throw core::FormatError("'" + path + "' nests joints " + std::to_string(depth) + " deep (more than " +
                                  std::to_string(core::kMaxTextNesting) + ")",
                              "a human or animal skeleton nests fewer than 30 joints deep");
    }
    CheckBvhText(text, path);  // before assimp believes its counts
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);  // fold FBX pivots into the bones
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    throw core::FormatError("cannot read mocap '" + path + "': " + (why.empty() ? "unknown error" : why),
                            "BVH and FBX are read through assimp; check the file is complete");
  }
  if (scene->mNumAnimations == 0 || scene->mAnimations[0]->mNumChannels == 0) {
    throw core::FormatError("'" + path + "' holds no animation", "a mocap clip needs animated joints");
  }
  const aiAnimation* animation = scene->mAnimations[0];
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < animation->mNumChannels; ++c) channels[animation->mChannels[c]->mNodeName.C_Str()] = animation->mChannels[c];
  const aiNode* root = FindRoot(scene->mRootNode, channels);
  if (!root) root = FirstAnimated(scene->mRootNode, channels);
  if (!root) throw core::FormatError("'" + path + "': no animated joint with children found");

  Clip clip;
  clip.source = path;
  clip.fps = animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 30.0;
  if (animation->mTicksPerSecond <= 0) core::LogWarning("'", path, "' gives no frame rate; assuming 30 fps");
  clip.num_frames = static_cast<int>(std::lround(animation->mDuration)) + 1;
  if (clip.num_frames < 1 || !std::isfinite(animation->mDuration)) {
    throw core::FormatError("'" + path + "': bad animation duration " + std::to_string(animation->mDuration));
  }

  std::vector<const aiNode*> nodes;   // skeleton in depth-first order, root first
  std::vector<const aiNode*> stack = {root};
  std::map<const aiNode*, int> index;
  while (!stack.empty()) {
    const aiNode* node = stack.back();
    stack.pop_back();
    MocapJoint joint;
    joint.name = node->mName.C_Str();
    joint.parent = node == root ? -1 : index.at(node->mParent);
    index[node] = static_cast<int>(nodes.size());
    nodes.push_back(node);
    clip.skeleton.joints.push_back(joint);
    for (unsigned c = node->mNumChildren; c-- > 0;) stack.push_back(node->mChildren[c]);
  }
  std::vector<const aiNode*> ancestors;  // scene root ... parent of root
  for (const aiNode* a = root->mParent; a; a = a->mParent) ancestors.insert(ancestors.begin(), a);

  auto channel_of = [&](const aiNode* node) -> const aiNodeAnim* {
    auto it = channels.find(node->mName.C_Str());
    return it == channels.end() ? nullptr : it->second;
  };
  auto root_world = [&](double tick, bool rest, double* scale) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (const aiNode* a : ancestors) m = m * LocalAt(a, rest ? nullptr : channel_of(a), tick);
    m = m * LocalAt(root, rest ? nullptr : channel_of(root), tick);
    return SplitScale(m, scale, "'" + path + "' node '" + root->mName.C_Str() + "'");
  };

  double scale = 1.0;
  Eigen::Isometry3d rest_root = root_world(0, true, &scale);
  const int n = clip.skeleton.size();
  for (int j = 0; j < n; ++j) {
    MocapJoint& joint = clip.skeleton.joints[j];
    if (j == 0) {
      joint.rest_translation = rest_root.translation();
      joint.rest_rotation = Eigen::Quaterniond(rest_root.linear());
      continue;
    }
    double s;
    Eigen::Isometry3d local = SplitScale(LocalAt(nodes[j], nullptr, 0), &s, "'" + path + "' node '" + joint.name + "'");
    joint.rest_translation = scale * local.translation();
    joint.rest_rotation = Eigen::Quaterniond(local.linear());
  }
  clip.translations.resize(static_cast<size_t>(clip.num_frames) * n);
  clip.rotations.resize(static_cast<size_t>(clip.num_frames) * n);
  for (int f = 0; f < clip.num_frames; ++f) {
    double s;
    Eigen::Isometry3d world = root_world(f, false, &s);
    clip.translations[f * n] = world.translation();
    clip.rotations[f * n] = Eigen::Quaterniond(world.linear());
    for (int j = 1; j < n; ++j) {
      Eigen::Isometry3d local = SplitScale(LocalAt(nodes[j], channel_of(nodes[j]), f), &s,
                                           "'" + path + "' node '" + clip.skeleton.joints[j].name + "'");
      clip.translations[f * n + j] = scale * local.translation();
      clip.rotations[f * n + j] = Eigen::Quaterniond(local.linear());
    }
  }
  return clip;
}

}  // namespace csi::mocap
