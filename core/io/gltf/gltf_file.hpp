#pragma once
// gltf_file: a glTF 2.0 file (.gltf with external or embedded buffers, or .glb) read with tinygltf
// (Debian's libtinygltf-dev) into a skewlab Scene: every node, its UTF-8 name, its parent, and its
// local transform as the file gives it (TRS, or a matrix kept as the matrix, with the status of its
// decomposition into the TRS the hierarchy holds). glTF's own rule is the plain matrix chain:
// world = parent world * local.
// It does: check what the hierarchy needs (node and child indices in range, one parent per node, no
// cycle, finite numbers, a 4x4 matrix or TRS of the right sizes) and say what is wrong in one line.
// It does NOT (yet) read skins, animations, meshes' vertices, materials or images (images are not
// decoded), and it writes nothing.
#include <skewlab/decompose/affine.hpp>
#include <skewlab/scene.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace skewlab::io {

/// One glTF node as the file gives it. Node i of GltfFile::nodes is node i of the scene's hierarchy.
struct GltfNode {
  int gltfIndex = -1;               // its index in the file's "nodes"
  std::string gltfName;             // its "name" as written (may be empty or repeated)
  bool fromMatrix = false;          // it gave "matrix" (else translation / rotation / scale)
  Mat4<double> local{1.0};          // its local matrix: the file's matrix, or T * R * S
  DecomposeStatus status = DecomposeStatus::ok;  // a matrix's decomposition (ok for TRS)
  double shearDropped = 0.0;        // ||local - T R diag(f k)||_F / ||local||_F: what the TRS of
                                    // the hierarchy cannot hold (0 for TRS nodes)
};

struct GltfFile {
  Scene scene;                  // parents first; names unique ("name", else "node N"; repeats "name#N")
  std::vector<GltfNode> nodes;  // in the hierarchy's order
  std::vector<std::string> warnings;  // tinygltf's, one line each
};

/// The file, or `error`: one line naming the file and what is wrong.
struct GltfLoadResult {
  std::optional<GltfFile> file;
  std::string error;
};

/// Reads `path` (.glb by its magic "glTF", else JSON glTF). Never throws.
GltfLoadResult loadGltfFile(const std::filesystem::path& path);

/// World matrices of `file` under glTF's own rule, the plain matrix chain of the nodes' local
/// matrices as the file gives them (double precision; a matrix node's shear included).
std::vector<Mat4<double>> gltfChainWorlds(const GltfFile& file);

}  // namespace skewlab::io
