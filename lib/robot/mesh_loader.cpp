#include "robot/mesh_loader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::robot {
namespace {

void Collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
             Mesh& out) {
  aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      aiVector3D p = transform * mesh->mVertices[v];
      out.vertices.emplace_back(static_cast<float>(p.x * scale.x()), static_cast<float>(p.y * scale.y()),
                                static_cast<float>(p.z * scale.z()));
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) Collect(scene, node->mChildren[c], transform, scale, out);
}

}  // namespace

std::shared_ptr<const Mesh> LoadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!core::FileExists(path)) {
    throw core::InputError("mesh file not found: '" + path + "'",
                           "pass the directory holding the package with --package_path (or set ROS_PACKAGE_PATH)");
  }
  Assimp::Importer importer;
  // ROS tools read COLLADA meshes in their own axes; assimp would rotate Z-up files to Y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) {
    throw core::FormatError("cannot read mesh '" + path + "': " + importer.GetErrorString(),
                            "supported: any format assimp reads (STL, DAE, OBJ, ...)");
  }
  auto mesh = std::make_shared<Mesh>();
  Collect(scene, scene->mRootNode, aiMatrix4x4(), scale, *mesh);
  if (mesh->vertices.empty()) throw core::FormatError("mesh '" + path + "' holds no vertices");
  return mesh;
}

}  // namespace csi::robot
