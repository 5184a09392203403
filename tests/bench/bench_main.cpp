// skewlab_bench: speed and accuracy of skewlab's decompositions beside glm::decompose and Eigen, and
// hierarchy-update throughput of every inheritance policy, on the same seeded data for every method.
// Prints a table (ns per item, ratios to glm::decompose and Eigen's SVD polar, accuracy) and writes
// it as JSON (--json FILE, atomically); --gbench also runs the Google Benchmark microbenchmarks.
// It does NOT assert targets (it reports them), is NOT a CTest test, and is NOT linked into core.
//
// Usage: skewlab_bench [--items N] [--reps R] [--json FILE] [--no-decompose] [--no-hierarchy]
//                      [--hierarchy-max N] [--filter SUBSTRING] [--gbench [google-benchmark flags]]
//   env SKEWLAB_BENCH_ITEMS=N is the same as --items N (default 1,000,000).
// Pin it to one core for stable numbers: taskset -c 1 skewlab_bench ...
#include "bench_data.hpp"

#include <skewlab/decompose/affine.hpp>
#include <skewlab/decompose/batch.hpp>
#include <skewlab/decompose/polar.hpp>
#include <skewlab/decompose/snuggle.hpp>
#include <skewlab/decompose/spectral.hpp>
#include <skewlab/io/atomic_write.hpp>
#include <skewlab/policies/decompose.hpp>
#include <skewlab/policy.hpp>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/matrix_decompose.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace skewlab::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Options {
  std::size_t items = 1000000;
  int reps = 5;
  std::string json;
  bool decomposition = true;
  bool hierarchy = true;
  std::size_t hierarchyMax = 1000000;
  bool gbench = false;
  std::vector<char*> gbenchArgs;
  std::string filter;  // decomposition methods whose name contains it (glm and Eigen's SVD always run)
};

// ---------------------------------------------------------------------------------------------
// Accuracy of one method over one data set (all in double).

struct Accuracy {
  double reconMedian = kNaN, reconMax = kNaN;  // ||X - Q S|| / ||X||   (spectral: ||S - U K U^T|| / ||S||)
  double orthMedian = kNaN, orthMax = kNaN;    // ||Q^T Q - I||         (spectral: ||U^T U - I||)
  double distMedian = kNaN, distMax = kNaN;    // ||Q - Q_svd||         (spectral: n/a)
  long long nonFinite = 0, wrongHanded = 0;    // spectral: wrongHanded = det U < 0
};

// Per-item output of a method for the accuracy pass: a = Q (or U), b = S (or diag k).
struct ItemOut {
  Mat3<double> a{1.0}, b{1.0};
};

enum class Kind { polar, spectral };

double frob(const Mat3<double>& m) {
  double s = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s += m[c][r] * m[c][r];
  return std::sqrt(s);
}
bool finite(const Mat3<double>& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}
double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
double maxOf(const std::vector<double>& v) { return v.empty() ? kNaN : *std::max_element(v.begin(), v.end()); }
Mat3<double> diagonal(double a, double b, double c) {
  Mat3<double> d(1.0);
  d[0][0] = a;
  d[1][1] = b;
  d[2][2] = c;
  return d;
}

template <class Scalar> Accuracy measure(Kind kind, const DataSet<Scalar>& data, const std::vector<ItemOut>& out) {
  Accuracy acc;
  std::vector<double> recon, orth, dist;
  recon.reserve(out.size());
  orth.reserve(out.size());
  dist.reserve(out.size());
  const Mat3<double> I(1.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const ItemOut& o = out[i];
    if (!finite(o.a) || !finite(o.b)) {
      ++acc.nonFinite;
      continue;
    }
    orth.push_back(frob(glm::transpose(o.a) * o.a - I));
    if (kind == Kind::polar) {
      const Mat3<double> x(Mat3<Scalar>(data.m[i]));
      recon.push_back(frob(x - o.a * o.b) / frob(x));
      dist.push_back(frob(o.a - data.polarRef[i]));
      if (glm::determinant(o.a) * glm::determinant(data.polarRef[i]) < 0) ++acc.wrongHanded;
    } else {
      const Mat3<double> s(data.stretch[i]);
      recon.push_back(frob(s - o.a * o.b * glm::transpose(o.a)) / frob(s));
      if (glm::determinant(o.a) < 0) ++acc.wrongHanded;
    }
  }
  acc.reconMedian = median(recon);
  acc.reconMax = maxOf(recon);
  acc.orthMedian = median(orth);
  acc.orthMax = maxOf(orth);
  if (kind == Kind::polar) {
    acc.distMedian = median(dist);
    acc.distMax = maxOf(dist);
  }
  return acc;
}

// ---------------------------------------------------------------------------------------------
// Output rows (table and JSON).

struct Row {
  std::string name, scalar, set, note;
  double nsPerItem = kNaN;
  std::size_t items = 0;
  std::optional<Accuracy> accuracy;
  double ratioGlm = kNaN, ratioEigen = kNaN;
  long long glmFalse = -1;
  long long fallbacks = -1;
  double nodesPerSecond = kNaN;
  int depth = -1;
};

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string toJson(const std::vector<Row>& rows, const std::string& cpu) {
  std::ostringstream o;
  o << "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    o << "  {\"name\": " << jsonString(r.name) << ", \"scalar\": " << jsonString(r.scalar) << ", \"set\": " << jsonString(r.set)
      << ", \"ns_per_item\": " << jsonNumber(r.nsPerItem) << ", \"items\": " << r.items
      << ", \"ratio_to_glm_decompose\": " << jsonNumber(r.ratioGlm) << ", \"ratio_to_eigen_svd_polar\": " << jsonNumber(r.ratioEigen);
    const Accuracy a = r.accuracy.value_or(Accuracy{});
    const bool has = r.accuracy.has_value();
    o << ", \"recon_median\": " << jsonNumber(a.reconMedian) << ", \"recon_max\": " << jsonNumber(a.reconMax)
      << ", \"orth_median\": " << jsonNumber(a.orthMedian) << ", \"orth_max\": " << jsonNumber(a.orthMax)
      << ", \"polar_dist_median\": " << jsonNumber(a.distMedian) << ", \"polar_dist_max\": " << jsonNumber(a.distMax)
      << ", \"non_finite\": " << (has ? std::to_string(a.nonFinite) : "null")
      << ", \"wrong_handed\": " << (has ? std::to_string(a.wrongHanded) : "null")
      << ", \"returned_false\": " << (r.glmFalse >= 0 ? std::to_string(r.glmFalse) : "null")
      << ", \"fallbacks\": " << (r.fallbacks >= 0 ? std::to_string(r.fallbacks) : "null")
      << ", \"nodes_per_s\": " << jsonNumber(r.nodesPerSecond) << ", \"depth\": " << (r.depth >= 0 ? std::to_string(r.depth) : "null")
      << ", \"cpu\": " << jsonString(cpu) << ", \"note\": " << jsonString(r.note) << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  o << "]\n";
  return o.str();
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Timing: each method runs over the whole array, reps times back to back after a warm-up run of its
// own (see runDecompositions); the median is reported.

template <class F> double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Scalar> struct Method {
  std::string name;
  Kind kind;
  std::string note;
  std::function<void()> runAll;                             // timed
  std::function<void(std::vector<ItemOut>&)> outputs;       // untimed, for the accuracy pass
  std::function<long long()> falseCount;                    // glm only
  std::vector<double> times;
  std::function<long long()> fallbackCount;  // untimed: items a direct method handed to its iterative fallback
};

template <class Scalar> Mat3<double> toD(const Mat3<Scalar>& m) { return Mat3<double>(m); }

template <class Scalar> std::vector<Method<Scalar>> makeMethods(const DataSet<Scalar>& data) {
  std::vector<Method<Scalar>> ms;
  const auto& m = data.m;
  const std::size_t n = m.size();
  auto polarMethod = [&](std::string name, PolarMethod method) {
    PolarOptions opts;
    opts.method = method;
    const char* note = method == PolarMethod::newton   ? "source text's iteration, cap 20"
                       : method == PolarMethod::scaled ? "Higham 1986 scaled Newton"
                                                       : "Horn's 4x4 eigenvector (Halley on the quartic, adjugate), scaled Newton fallback";
    ms.push_back({name, Kind::polar, note,
                  [&m, opts] {
                    for (const auto& x : m) {
                      const PolarResult<Scalar> r = polarDecompose(linearPart(x), opts);
                      benchmark::DoNotOptimize(r);
                    }
                  },
                  [&m, opts](std::vector<ItemOut>& out) {
                    for (std::size_t i = 0; i < m.size(); ++i) {
                      const PolarResult<Scalar> r = polarDecompose(linearPart(m[i]), opts);
                      out[i] = {toD(r.Q), toD(r.S)};
                    }
                  },
                  {}, {}, {}});
  };
  polarMethod("polar_newton", PolarMethod::newton);
  polarMethod("polar_scaled", PolarMethod::scaled);
  polarMethod("polar_quaternion", PolarMethod::quaternion);
  ms.back().fallbackCount = [&m] {
    long long n = 0;
    for (const auto& x : m) {
      const PolarResult<Scalar> r = polarDecompose(linearPart(x), {PolarMethod::quaternion});
      n += r.status == DecomposeStatus::ok && r.methodUsed != PolarMethod::quaternion;
    }
    return n;
  };

  const auto& s = data.stretch;
  auto spectralMethod = [&](std::string name, SpectralMethod method) {
    SpectralOptions opts;
    opts.method = method;
    ms.push_back({name, Kind::spectral, "on S = V diag(s) V^T of the reference SVD",
                  [&s, opts] {
                    for (const auto& x : s) {
                      const SpectralResult<Scalar> r = spectralDecompose(x, opts);
                      benchmark::DoNotOptimize(r);
                    }
                  },
                  [&s, opts](std::vector<ItemOut>& out) {
                    for (std::size_t i = 0; i < s.size(); ++i) {
                      const SpectralResult<Scalar> r = spectralDecompose(s[i], opts);
                      out[i] = {toD(r.U), diagonal(r.k.x, r.k.y, r.k.z)};
                    }
                  },
                  {}, {}, {}});
  };
  spectralMethod("spectral_jacobi", SpectralMethod::jacobi);
  spectralMethod("spectral_qr", SpectralMethod::qr);
  spectralMethod("spectral_direct", SpectralMethod::direct);
  ms.back().fallbackCount = [&s] {
    long long n = 0;
    for (const auto& x : s) n += spectralDecompose(x, {SpectralMethod::direct}).methodUsed != SpectralMethod::direct;
    return n;
  };

  // Snuggle input: Jacobi's (U, k) of the same stretch matrices, computed once, untimed.
  auto snuggleIn = std::make_shared<std::vector<SpectralResult<Scalar>>>(n);
  for (std::size_t i = 0; i < n; ++i) (*snuggleIn)[i] = spectralDecompose(s[i]);
  auto snuggleMethod = [&](std::string name, SnuggleAngles angles, std::string note) {
    ms.push_back({name, Kind::spectral, note,
                  [snuggleIn, angles] {
                    for (const auto& e : *snuggleIn) {
                      const SnuggleResult<Scalar> r = snuggle(e.U, e.k, Mat3<Scalar>(Scalar(1)), angles);
                      benchmark::DoNotOptimize(r);
                    }
                  },
                  [snuggleIn, angles](std::vector<ItemOut>& out) {
                    for (std::size_t i = 0; i < snuggleIn->size(); ++i) {
                      const SnuggleResult<Scalar> r = snuggle((*snuggleIn)[i].U, (*snuggleIn)[i].k, Mat3<Scalar>(Scalar(1)), angles);
                      out[i] = {toD(r.U), diagonal(r.k.x, r.k.y, r.k.z)};
                    }
                  },
                  {}, {}, {}});
  };
  snuggleMethod("snuggle", SnuggleAngles::chosen, "identity reference, 24 traces, angle of the winner only, on Jacobi's (U, k)");
  snuggleMethod("snuggle_all_angles", SnuggleAngles::all, "as snuggle, plus all 24 candidate angles (the explorer's table)");

  auto fromAffine = [](const AffineDecomposition<Scalar>& d) {
    return ItemOut{toD(d.F * d.R), toD(d.U) * diagonal(d.k.x, d.k.y, d.k.z) * glm::transpose(toD(d.U))};
  };
  ms.push_back({"affine", Kind::polar, "affineDecompose, default options = the policies' (no residuals, no candidate angles)",
                [&m] {
                  for (const auto& x : m) {
                    const AffineDecomposition<Scalar> d = affineDecompose(x);
                    benchmark::DoNotOptimize(d);
                  }
                },
                [&m, fromAffine](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < m.size(); ++i) out[i] = fromAffine(affineDecompose(m[i]));
                },
                {}, {}, {}});
  const AffineOptions diagnostics = withDiagnostics();
  ms.push_back({"affine_diagnostics", Kind::polar, "affineDecompose with withDiagnostics() (+ residuals + 24 angles, what the CLI's decompose asks for)",
                [&m, diagnostics] {
                  for (const auto& x : m) {
                    const AffineDecomposition<Scalar> d = affineDecompose(x, diagnostics);
                    benchmark::DoNotOptimize(d);
                  }
                },
                [&m, fromAffine, diagnostics](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < m.size(); ++i) out[i] = fromAffine(affineDecompose(m[i], diagnostics));
                },
                {}, {}, {}});

  AffineOptions direct;
  direct.polar.method = PolarMethod::quaternion;
  direct.spectral.method = SpectralMethod::direct;
  ms.push_back({"affine_direct", Kind::polar, "affineDecompose, policies' options, quaternion polar + direct spectral",
                [&m, direct] {
                  for (const auto& x : m) {
                    const AffineDecomposition<Scalar> d = affineDecompose(x, direct);
                    benchmark::DoNotOptimize(d);
                  }
                },
                [&m, fromAffine, direct](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < m.size(); ++i) out[i] = fromAffine(affineDecompose(m[i], direct));
                },
                {}, {}, {}});
  ms.back().fallbackCount = [&m, direct] {
    long long n = 0;
    for (const auto& x : m) {
      const AffineDecomposition<Scalar> d = affineDecompose(x, direct);
      n += d.status == DecomposeStatus::ok &&
           (d.polarMethodUsed != PolarMethod::quaternion || d.spectralMethodUsed != SpectralMethod::direct);
    }
    return n;
  };

  // A shear-free rebuild Q diag(k): its Q is the normalised columns, S = sym(Q^T X).
  auto fromRebuilt = [&m](std::size_t i, const Mat4<Scalar>& rebuilt) {
    Mat3<double> q = Mat3<double>(Mat3<Scalar>(rebuilt));
    for (int c = 0; c < 3; ++c) q[c] = q[c] / glm::length(q[c]);
    const Mat3<double> qtx = glm::transpose(q) * Mat3<double>(Mat3<Scalar>(m[i]));
    return ItemOut{q, (qtx + glm::transpose(qtx)) * 0.5};
  };
  ms.push_back({"affine_rebuild", Kind::polar, "affineDecompose (default options) + recomposeShearFree: the scalar per-node work",
                [&m] {
                  for (const auto& x : m) {
                    const Mat4<Scalar> r = recomposeShearFree(affineDecompose(x));
                    benchmark::DoNotOptimize(r);
                  }
                },
                [&m, fromRebuilt](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < m.size(); ++i)
                    out[i] = fromRebuilt(i, recomposeShearFree(affineDecompose(m[i])));
                },
                {}, {}, {}});

  // Batched paths: one call over the whole array.
  auto batchOut = std::make_shared<BatchDecomposition<Scalar>>();
  auto rebuiltOut = std::make_shared<std::vector<Mat4<Scalar>>>(n);
  std::vector<BatchKernel> kernels{BatchKernel::scalar};
  for (BatchKernel simd : {BatchKernel::avx2, BatchKernel::avx512})
    if (std::is_same_v<Scalar, float> && batchKernelAvailable(simd)) kernels.push_back(simd);
  for (BatchKernel kernel : kernels) {
    const BatchOptions opts{kernel};
    const std::string k(toString(kernel));
    const BatchReport split = rebuildShearFreeBatch<Scalar>(m, *rebuiltOut, opts);
    const std::string splitNote = ": " + std::to_string(split.vectorItems) + " vector / " + std::to_string(split.scalarItems) +
                                  " scalar items, max Newton steps " + std::to_string(split.maxPolarIterations) +
                                  ", max Jacobi sweeps " + std::to_string(split.maxJacobiSweeps);
    ms.push_back({"batch_affine_" + k, Kind::polar, "affineDecomposeBatch, " + k + " kernel" + splitNote,
                  [&m, batchOut, opts] { benchmark::DoNotOptimize(affineDecomposeBatch<Scalar>(m, *batchOut, opts)); },
                  [&m, batchOut, opts](std::vector<ItemOut>& out) {
                    affineDecomposeBatch<Scalar>(m, *batchOut, opts);
                    for (std::size_t i = 0; i < m.size(); ++i) {
                      const Vec3<Scalar> kk = batchOut->k[i];
                      const Mat3<double> u = toD(batchOut->U[i]);
                      out[i] = {toD(batchOut->R[i]) * double(batchOut->f[i]), u * diagonal(kk.x, kk.y, kk.z) * glm::transpose(u)};
                    }
                  },
                  {}, {}, {}});
    ms.push_back({"batch_rebuild_" + k, Kind::polar, "rebuildShearFreeBatch, " + k + " kernel" + splitNote,
                  [&m, rebuiltOut, opts] { benchmark::DoNotOptimize(rebuildShearFreeBatch<Scalar>(m, *rebuiltOut, opts)); },
                  [&m, rebuiltOut, opts, fromRebuilt](std::vector<ItemOut>& out) {
                    rebuildShearFreeBatch<Scalar>(m, *rebuiltOut, opts);
                    for (std::size_t i = 0; i < m.size(); ++i) out[i] = fromRebuilt(i, (*rebuiltOut)[i]);
                  },
                  {}, {}, {}});
  }

  // glm::decompose: Gram-Schmidt (unmatrix, Graphics Gems II), not polar. Its Q is the rotation
  // times the sign it folds into the scale (a mirror negates all three scales).
  auto glmItem = [](const Mat4<Scalar>& x, ItemOut* out) {
    Vec3<Scalar> scale, translation, skew;
    Quat<Scalar> orientation;
    Vec4<Scalar> perspective;
    const bool ok = glm::decompose(x, scale, orientation, translation, skew, perspective);
    if (out) {
      const Mat3<double> q = toD(glm::mat3_cast(orientation)) * (scale.x < 0 ? -1.0 : 1.0);
      const Mat3<double> qtx = glm::transpose(q) * Mat3<double>(Mat3<Scalar>(x));
      *out = ok ? ItemOut{q, (qtx + glm::transpose(qtx)) * 0.5} : ItemOut{Mat3<double>(kNaN), Mat3<double>(kNaN)};
    }
    benchmark::DoNotOptimize(scale);
    benchmark::DoNotOptimize(orientation);
    benchmark::DoNotOptimize(translation);
    benchmark::DoNotOptimize(skew);
    benchmark::DoNotOptimize(perspective);
    return ok;
  };
  ms.push_back({"glm_decompose", Kind::polar, "Gram-Schmidt, NOT polar; false results counted as non-finite",
                [&m, glmItem] {
                  for (const auto& x : m) benchmark::DoNotOptimize(glmItem(x, nullptr));
                },
                [&m, glmItem](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < m.size(); ++i) glmItem(m[i], &out[i]);
                },
                [&m, glmItem] {
                  long long f = 0;
                  for (const auto& x : m) f += glmItem(x, nullptr) ? 0 : 1;
                  return f;
                },
                {}, {}});

  // Eigen: JacobiSVD polar Q = U V^T (its sign f = sign det Q, R = f Q: the "det fix" taken from Q
  // itself as skewlab does), S = V diag(s) V^T.
  auto svdItem = [](const Mat4<Scalar>& x, ItemOut* out) {
    const Eigen::JacobiSVD<EMat3<Scalar>> svd(toEigen(linearPart(x)), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const EMat3<Scalar> q = svd.matrixU() * svd.matrixV().transpose();
    const Scalar f = q.determinant() < 0 ? Scalar(-1) : Scalar(1);
    const EMat3<Scalar> r = f * q;
    const EMat3<Scalar> s = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(s);
    if (out) *out = {toD(fromEigen<Scalar>(q)), toD(fromEigen<Scalar>(s))};
  };
  ms.push_back({"eigen_svd_polar", Kind::polar, "Eigen JacobiSVD, Q = U V^T, R = sign(det Q) Q",
                [&m, svdItem] {
                  for (const auto& x : m) svdItem(x, nullptr);
                },
                [&m, svdItem](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < m.size(); ++i) svdItem(m[i], &out[i]);
                },
                {}, {}, {}});
  auto directItem = [](const Mat3<Scalar>& sIn, ItemOut* out) {
    Eigen::SelfAdjointEigenSolver<EMat3<Scalar>> es;
    es.computeDirect(toEigen(sIn));
    benchmark::DoNotOptimize(es.eigenvalues());
    benchmark::DoNotOptimize(es.eigenvectors());
    if (out) {
      const auto& k = es.eigenvalues();
      *out = {toD(fromEigen<Scalar>(es.eigenvectors())), diagonal(k(0), k(1), k(2))};
    }
  };
  ms.push_back({"eigen_direct", Kind::spectral, "SelfAdjointEigenSolver::computeDirect (closed form; U may have det -1)",
                [&s, directItem] {
                  for (const auto& x : s) directItem(x, nullptr);
                },
                [&s, directItem](std::vector<ItemOut>& out) {
                  for (std::size_t i = 0; i < s.size(); ++i) directItem(s[i], &out[i]);
                },
                {}, {}, {}});
  return ms;
}

template <class Scalar>
void runDecompositions(const DataSet<Scalar>& data, int reps, const std::string& filter, std::vector<Row>& rows) {
  const char* scalarName = std::is_same_v<Scalar, float> ? "float" : "double";
  std::vector<Method<Scalar>> ms = makeMethods(data);
  std::erase_if(ms, [&](const Method<Scalar>& m) {
    return m.name.find(filter) == std::string::npos && m.name != "glm_decompose" && m.name != "eigen_svd_polar";
  });
  // Each method's repetitions run back to back, after a warm-up run of its own: the speed of a
  // method depends on what ran just before it on this CPU (docs/notes.md, 2026-12-18), so a method
  // is timed only after itself.
  for (auto& method : ms) {
    method.runAll();  // warm-up: page in the data and the code, and leave the CPU in this method's state
    for (int r = 0; r < reps; ++r) method.times.push_back(seconds(method.runAll));
  }
  std::vector<ItemOut> out(data.m.size());
  const std::size_t first = rows.size();
  double glmNs = kNaN, eigenNs = kNaN;
  for (auto& method : ms) {
    Row row;
    row.name = method.name;
    row.scalar = scalarName;
    row.set = familyName(data.family);
    row.note = method.note;
    row.items = data.m.size();
    row.nsPerItem = median(method.times) * 1e9 / double(data.m.size());
    method.outputs(out);
    row.accuracy = measure(method.kind, data, out);
    if (method.falseCount) row.glmFalse = method.falseCount();
    if (method.fallbackCount) row.fallbacks = method.fallbackCount();
    if (method.name == "glm_decompose") glmNs = row.nsPerItem;
    if (method.name == "eigen_svd_polar") eigenNs = row.nsPerItem;
    rows.push_back(row);
  }
  for (std::size_t i = first; i < rows.size(); ++i) {
    rows[i].ratioGlm = rows[i].nsPerItem / glmNs;
    rows[i].ratioEigen = rows[i].nsPerItem / eigenNs;
  }
}

void printDecompositionTable(const std::vector<Row>& rows) {
  std::printf("\n%-14s %-6s %-22s %9s %7s %7s | %-19s | %-19s | %-19s | %6s %6s %6s %7s\n", "set", "scalar", "method", "ns/item",
              "x glm", "x svd", "recon med / max", "|QtQ-I| med / max", "|Q-Qsvd| med / max", "nonfin", "wrongH", "false", "fallbk");
  for (const Row& r : rows) {
    if (!r.accuracy) continue;
    const Accuracy& a = *r.accuracy;
    std::printf("%-14s %-6s %-22s %9.1f %7.2f %7.2f | %8.1e / %8.1e | %8.1e / %8.1e | %8.1e / %8.1e | %6lld %6lld %6s %7s\n",
                r.set.c_str(), r.scalar.c_str(), r.name.c_str(), r.nsPerItem, r.ratioGlm, r.ratioEigen, a.reconMedian,
                a.reconMax, a.orthMedian, a.orthMax, a.distMedian, a.distMax, a.nonFinite, a.wrongHanded,
                r.glmFalse >= 0 ? std::to_string(r.glmFalse).c_str() : "-",
                r.fallbacks >= 0 ? std::to_string(r.fallbacks).c_str() : "-");
  }
  for (const Row& r : rows)
    if (r.name.rfind("batch_rebuild", 0) == 0) std::printf("%s %s %s %s\n", r.set.c_str(), r.scalar.c_str(), r.name.c_str(), r.note.c_str());
  std::printf("notes: glm_decompose is Gram-Schmidt (unmatrix), not a polar decomposition; its 'false' results count as "
              "non-finite.\n       spectral_*, snuggle and eigen_direct rows: recon = ||S - U K U^T||/||S||, orth = ||U^T U - I||, "
              "wrongH = det U < 0.\n       *_rebuild rows: Q = normalised columns of the rebuilt T R diag(f k), S = sym(Q^T X).\n");
}

// ---------------------------------------------------------------------------------------------
// Hierarchy updates.

// The source text's GetWorldMatrix: recursion that recomputes every ancestor, O(depth) per node.
template <class Scalar> Mat4<Scalar> recursiveWorld(const HierarchyT<Scalar>& h, NodeIndex i) {
  const Mat4<Scalar> local = toMatrix(h[i].local);
  return h[i].parent == kNoParent ? local : recursiveWorld(h, h[i].parent) * local;
}

void runHierarchy(const Options& options, std::vector<Row>& rows) {
  const std::size_t sizes[] = {1000, 10000, 100000, 1000000};
  const int depths[] = {1, 10, 100, 1000};
  const char* policies[] = {"chain", "trs", "decompose", "decompose-temporal"};
  std::printf("\nhierarchy update, float, nodes per second (M = million), median of %d; chains of depth+1 nodes\n", options.reps);
  std::printf("%-9s %-6s %12s %12s %12s %12s %12s %12s\n", "N", "depth", "chain", "trs", "decompose", "decomp-temp",
              "decomp-scalar", "recursive");
  double maxBatchDeviation = 0;
  std::map<int, double> batchDeviationByDepth;  // the same, per chain depth (differences compound down a chain)
  for (std::size_t n : sizes) {
    if (n > options.hierarchyMax) continue;
    for (int depth : depths) {
      const HierarchyT<float> h = chainForest<float>(n, depth, 1234u + n + static_cast<std::size_t>(depth));
      std::vector<Mat4<float>> world(n), reference(n);
      // Per evaluation time: evaluations repeated until >= 20 ms per repetition, median over reps.
      auto timeIt = [&](const std::function<void()>& evaluate) {
        evaluate();  // warm-up (also fills the temporal policy's history)
        std::vector<double> perEval;
        for (int r = 0; r < options.reps; ++r) {
          int evals = 0;
          const double t = seconds([&] {
            const auto t0 = std::chrono::steady_clock::now();
            do {
              evaluate();
              ++evals;
            } while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 0.02);
          });
          perEval.push_back(t / evals);
          if (t > 2.0) break;  // one long repetition is already stable; keep the total run short
        }
        return median(perEval);
      };
      auto addRow = [&](const std::string& policy, double secondsPerEval, const std::string& note) {
        Row row;
        row.name = policy + " N=" + std::to_string(n) + " depth=" + std::to_string(depth);
        row.scalar = "float";
        row.set = "hierarchy";
        row.items = n;
        row.depth = depth;
        row.nsPerItem = secondsPerEval * 1e9 / double(n);
        row.nodesPerSecond = double(n) / secondsPerEval;
        row.note = note;
        rows.push_back(row);
        return row.nodesPerSecond;
      };
      std::printf("%-9zu %-6d", n, depth);
      for (const char* name : policies) {
        auto policy = makePolicy<float>(name);
        const double t = timeIt([&] { policy->evaluateInto(h, world); });
        if (std::string(name) == "decompose") reference = world;
        std::printf(" %11.2fM", addRow(name, t, "skewlab::makePolicy") / 1e6);
      }
      // The decompose policy with the scalar batch kernel: the per-node affineDecompose path, the
      // reference the (automatic: AVX-512 or AVX2) policy above is compared against.
      DecomposePolicy<float> scalarDecompose(BatchKernel::scalar);
      const double ts = timeIt([&] { scalarDecompose.evaluateInto(h, world); });
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r)
          {
            const double deviation = double(std::abs(world[i][c][r] - reference[i][c][r])) /
                                     (1.0 + double(std::abs(reference[i][c][r])));
            maxBatchDeviation = std::max(maxBatchDeviation, deviation);
            batchDeviationByDepth[depth] = std::max(batchDeviationByDepth[depth], deviation);
          }
      std::printf(" %11.2fM", addRow("decompose_scalar", ts, "DecomposePolicy(BatchKernel::scalar): affineDecompose per node") / 1e6);
      // Recursive: O(N depth) products; skipped where that is > 10^8 (N = 10^6, depth 1000: ~5e8 products).
      if (double(n) * depth > 1e8) {
        std::printf(" %12s\n", "skipped");
      } else {
        const double tr = timeIt([&] {
          for (NodeIndex i = 0; i < h.size(); ++i) world[i] = recursiveWorld(h, i);
          benchmark::DoNotOptimize(world.data());
        });
        std::printf(" %11.2fM\n", addRow("recursive", tr, "source text's recursive GetWorldMatrix, O(N depth)") / 1e6);
      }
      std::fflush(stdout);
    }
  }
  std::printf("recursive skipped at N x depth > 1e8 (N = 1e6, depth = 1000: ~5e8 matrix products per update).\n");
  std::printf("decompose (automatic kernel) vs decompose_scalar: max |difference| / (1 + |entry|) over all nodes = %.3g\n",
              maxBatchDeviation);
  std::printf("  by chain depth:");
  for (const auto& [depth, deviation] : batchDeviationByDepth) std::printf(" %d: %.3g", depth, deviation);
  std::printf("\n");
}

// ---------------------------------------------------------------------------------------------
// Google Benchmark microbenchmarks over a 4096-item slice of the regular data (--gbench).

template <class Scalar> void registerMicro(const std::shared_ptr<DataSet<Scalar>>& data) {
  const std::string suffix = std::is_same_v<Scalar, float> ? "<float>" : "<double>";
  auto reg = [&](const std::string& name, std::function<void(const Mat4<Scalar>&)> item) {
    benchmark::RegisterBenchmark((name + suffix).c_str(), [data, item](benchmark::State& state) {
      const std::size_t slice = std::min<std::size_t>(4096, data->m.size());
      for (auto _ : state)
        for (std::size_t i = 0; i < slice; ++i) item(data->m[i]);
      state.counters["ns_per_item"] = benchmark::Counter(double(state.iterations()) * double(slice) * 1e-9,
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    });
  };
  reg("polar_scaled", [](const Mat4<Scalar>& x) { benchmark::DoNotOptimize(polarDecompose(linearPart(x))); });
  reg("affine", [](const Mat4<Scalar>& x) { benchmark::DoNotOptimize(affineDecompose(x)); });
  reg("affine_diagnostics", [](const Mat4<Scalar>& x) { benchmark::DoNotOptimize(affineDecompose(x, withDiagnostics())); });
  reg("glm_decompose", [](const Mat4<Scalar>& x) {
    Vec3<Scalar> s, t, k;
    Quat<Scalar> q;
    Vec4<Scalar> p;
    benchmark::DoNotOptimize(glm::decompose(x, s, q, t, k, p));
    benchmark::DoNotOptimize(q);
  });
  reg("eigen_svd_polar", [](const Mat4<Scalar>& x) {
    const Eigen::JacobiSVD<EMat3<Scalar>> svd(toEigen(linearPart(x)), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const EMat3<Scalar> q = svd.matrixU() * svd.matrixV().transpose();
    benchmark::DoNotOptimize(q);
  });
  benchmark::RegisterBenchmark(("batch_rebuild" + suffix).c_str(), [data](benchmark::State& state) {
    const std::size_t slice = std::min<std::size_t>(4096, data->m.size());
    std::vector<Mat4<Scalar>> out(slice);
    const std::span<const Mat4<Scalar>> in(data->m.data(), slice);
    for (auto _ : state) benchmark::DoNotOptimize(rebuildShearFreeBatch<Scalar>(in, out));
    state.counters["ns_per_item"] = benchmark::Counter(double(state.iterations()) * double(slice) * 1e-9,
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  });
}

Options parse(int argc, char** argv) {
  Options o;
  if (const char* env = std::getenv("SKEWLAB_BENCH_ITEMS")) o.items = std::strtoull(env, nullptr, 10);
  o.gbenchArgs.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "skewlab_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--items") o.items = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--reps") o.reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--json") o.json = next();
    else if (a == "--no-decompose") o.decomposition = false;
    else if (a == "--no-hierarchy") o.hierarchy = false;
    else if (a == "--hierarchy-max") o.hierarchyMax = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--gbench") o.gbench = true;
    else if (a == "--filter") o.filter = next();
    else if (a.rfind("--benchmark_", 0) == 0) o.gbenchArgs.push_back(argv[i]);
    else {
      std::fprintf(stderr,
                   "usage: skewlab_bench [--items N] [--reps R] [--json FILE] [--no-decompose] [--no-hierarchy]\n"
                   "                     [--hierarchy-max N] [--filter SUBSTRING] [--gbench [--benchmark_...]]\n");
      std::exit(a == "--help" || a == "-h" ? 0 : 2);
    }
  }
  o.items = std::max<std::size_t>(o.items, 8);
  return o;
}

}  // namespace
}  // namespace skewlab::bench

int main(int argc, char** argv) {
  using namespace skewlab::bench;
  Options options = parse(argc, argv);
  const std::string cpu = cpuModel();
  std::printf("skewlab_bench: CPU \"%s\", %zu regular + %zu near-singular items, %d repetitions (median)\n", cpu.c_str(),
              options.items, options.items / 4, options.reps);
  {
    skewlab::BatchDecomposition<float> probe;
    const skewlab::BatchReport r = skewlab::affineDecomposeBatch<float>({}, probe);  // resolves automatic
    std::printf("batch kernel (automatic, used by the decompose policy): %s; avx2 %s, avx512 %s\n",
                std::string(skewlab::toString(r.kernel)).c_str(),
                skewlab::batchKernelAvailable(skewlab::BatchKernel::avx2) ? "available" : "unavailable",
                skewlab::batchKernelAvailable(skewlab::BatchKernel::avx512) ? "available" : "unavailable");
  }
  std::vector<Row> rows;
  std::shared_ptr<DataSet<float>> microFloat;
  std::shared_ptr<DataSet<double>> microDouble;
  if (options.decomposition) {
    for (Family family : {Family::regular, Family::nearSingular}) {
      const std::size_t count = family == Family::regular ? options.items : std::max<std::size_t>(options.items / 4, 8);
      const auto source = affineMatrices(count, family, family == Family::regular ? 42u : 43u);
      {
        auto data = std::make_shared<DataSet<float>>(makeDataSet<float>(source, family));
        runDecompositions(*data, options.reps, options.filter, rows);
        if (family == Family::regular && options.gbench) microFloat = data;
      }
      {
        auto data = std::make_shared<DataSet<double>>(makeDataSet<double>(source, family));
        runDecompositions(*data, options.reps, options.filter, rows);
        if (family == Family::regular && options.gbench) microDouble = data;
      }
    }
    printDecompositionTable(rows);
  }
  if (options.hierarchy) runHierarchy(options, rows);
  if (!options.json.empty()) {
    const skewlab::WriteResult w = skewlab::writeFileAtomically(options.json, toJson(rows, cpu));
    if (!w) {
      std::fprintf(stderr, "skewlab_bench: %s\n", w.error.c_str());
      return 1;
    }
    std::printf("wrote %zu rows to %s\n", rows.size(), options.json.c_str());
  }
  if (options.gbench) {
    if (!microFloat) {
      const auto source = affineMatrices(4096, Family::regular, 42u);
      microFloat = std::make_shared<DataSet<float>>(makeDataSet<float>(source, Family::regular));
      microDouble = std::make_shared<DataSet<double>>(makeDataSet<double>(source, Family::regular));
    }
    registerMicro(microFloat);
    registerMicro(microDouble);
    int gargc = static_cast<int>(options.gbenchArgs.size());
    benchmark::Initialize(&gargc, options.gbenchArgs.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  return 0;
}
