#pragma once
// gltf_file: a glTF 2.0 file (.gltf with external or embedded buffers, or .glb) read with tinygltf
// (Debian's libtinygltf-dev) into a skewlab Scene: every node, its UTF-8 name, its parent, and its
// local transform as the file gives it (TRS, or a matrix kept as the matrix, with the status of its
// decomposition into the TRS the hierarchy holds). glTF's own rule is the plain matrix chain:
// world = parent world * local.
// It does: check what the hierarchy needs (node and child indices in range, one parent per node, no
// cycle, finite numbers, a 4x4 matrix or TRS of the right sizes) and say what is wrong in one line.
// Animations: every TRS channel (linear, step and cubic-spline samplers, float keys) is read and
// checked (accessor kinds and sizes, key times increasing, finite values, a channel's node in range
// and not a matrix node), and sampleGltfPose gives every node's local at a time.
// It does NOT (yet) read skins, morph-target weights (their channels are skipped with a warning),
// sparse or integer-normalised animation accessors (refused in one line), meshes' vertices,
// materials or images (images are not decoded), and it writes nothing.
#include <skewlab/decompose/affine.hpp>
#include <skewlab/scene.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::io {

/// One glTF node as the file gives it. Node i of GltfFile::nodes is node i of the scene's hierarchy.
struct GltfNode {
  int gltfIndex = -1;               // its index in the file's "nodes"
  std::string gltfName;             // its "name" as written (may be empty or repeated)
  bool fromMatrix = false;          // it gave "matrix" (else translation / rotation / scale)
  Mat4<double> local{1.0};          // its local matrix: the file's matrix, or T * R * S
  TransformT<double> trs;           // its TRS as the file gives it (identity for a matrix node)
  DecomposeStatus status = DecomposeStatus::ok;  // a matrix's decomposition (ok for TRS)
  double shearDropped = 0.0;        // ||local - T R diag(f k)||_F / ||local||_F: what the TRS of
                                    // the hierarchy cannot hold (0 for TRS nodes)
};

/// The part of a node's TRS that an animation channel drives.
enum class GltfPath { translation, rotation, scale };
/// A sampler's interpolation (glTF 2.0, 3.11): LINEAR (slerp for rotations), STEP, CUBICSPLINE.
enum class GltfInterpolation { linear, step, cubicspline };

/// Numbers per value of a channel on `path`: 4 for a rotation (x y z w), 3 otherwise.
constexpr int gltfValueWidth(GltfPath path) { return path == GltfPath::rotation ? 4 : 3; }
/// Values per key: a cubic spline stores in-tangent, value, out-tangent; the others one value.
constexpr int gltfValuesPerKey(GltfInterpolation interpolation) { return interpolation == GltfInterpolation::cubicspline ? 3 : 1; }

/// One channel with its sampler's keys. `values` holds gltfValuesPerKey values of gltfValueWidth
/// numbers per key, in the file's order.
struct GltfChannel {
  NodeIndex node = kNoParent;  // the hierarchy's index of the animated node
  GltfPath path = GltfPath::translation;
  GltfInterpolation interpolation = GltfInterpolation::linear;
  std::vector<double> times;   // seconds, strictly increasing, at least one
  std::vector<double> values;
};

struct GltfAnimation {
  std::string name;  // the file's, else "animation N"
  std::vector<GltfChannel> channels;
  double start = 0.0, end = 0.0;  // the first and last key time over its channels
};

struct GltfFile {
  Scene scene;                  // parents first; names unique ("name", else "node N"; repeats "name#N")
  std::vector<GltfNode> nodes;  // in the hierarchy's order
  std::vector<GltfAnimation> animations;  // in the file's order
  std::vector<std::string> warnings;  // tinygltf's and skipped channels', one line each
};

/// The file, or `error`: one line naming the file and what is wrong.
struct GltfLoadResult {
  std::optional<GltfFile> file;
  std::string error;
};

/// Reads `path` (.glb by its magic "glTF", else JSON glTF). Never throws.
GltfLoadResult loadGltfFile(const std::filesystem::path& path);

/// The same from bytes in memory (.glb by its magic, else JSON glTF), named `source` in errors and
/// as the scene's name. Reads no file: a buffer given by an external URI is an error (embedded
/// base64 data URIs and a .glb's BIN chunk work). Never throws.
GltfLoadResult loadGltfBytes(std::string_view bytes, const std::string& source);

/// World matrices of `file` under glTF's own rule, the plain matrix chain of the nodes' local
/// matrices as the file gives them (double precision; a matrix node's shear included).
std::vector<Mat4<double>> gltfChainWorlds(const GltfFile& file);

/// The same chain on other local matrices (one per node, in the hierarchy's order), e.g. a pose's.
/// Precondition: locals.size() == file.nodes.size().
std::vector<Mat4<double>> gltfChainWorlds(const GltfFile& file, std::span<const Mat4<double>> locals);

/// Every node's local transform at time t of one animation: the rest TRS with each channel's value
/// at t. Before a channel's first key it holds the first value, after the last key the last. LINEAR
/// interpolates T and S linearly and R by slerp (the shorter arc); STEP holds a key until the next;
/// CUBICSPLINE is the glTF Hermite spline p(s) = (2s^3-3s^2+1) v_k + (s^3-2s^2+s) d b_k +
/// (-2s^3+3s^2) v_k+1 + (s^3-s^2) d a_k+1 with d the key interval, s in [0, 1]. Rotations are
/// normalised after interpolation. Matrix nodes (never animated) keep their matrix.
struct GltfPose {
  std::vector<Mat4<double>> locals;          // per node: T * R * S, or the file's matrix
  std::vector<TransformT<double>> trs;       // per node: the TRS (a matrix node: the hierarchy's)
};
GltfPose sampleGltfPose(const GltfFile& file, const GltfAnimation& animation, double t);

/// `file.scene` with every node's local set to the pose's TRS, for a policy to evaluate.
Scene gltfPoseScene(const GltfFile& file, const GltfPose& pose);

}  // namespace skewlab::io
