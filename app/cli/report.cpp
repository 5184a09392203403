#include "cli/report.hpp"

#include "text/number_format.hpp"

#include <skewlab/io/float_text.hpp>

#include <cmath>
#include <cstdlib>

namespace skewlab::cli {

nlohmann::ordered_json jsonNumber(float value) {
  if (!std::isfinite(value)) return nullptr;
  return shortestDecimal(value);
}

nlohmann::ordered_json jsonNumber(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

namespace {
bool isFlatArray(const nlohmann::ordered_json& v) {
  if (!v.is_array()) return false;
  for (const auto& e : v)
    if (e.is_structured()) return false;
  return true;
}

void appendPretty(std::string& out, const nlohmann::ordered_json& v, int indent) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + nlohmann::ordered_json(it.key()).dump() + ": ";
      appendPretty(out, it.value(), indent + 2);
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (v.is_array() && !v.empty() && !isFlatArray(v)) {
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i > 0) out += ",\n";
      out += pad;
      appendPretty(out, v[i], indent + 2);
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
  } else if (v.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i > 0 ? ", " : "") + v[i].dump();
    out += "]";
  } else {
    out += v.dump();
  }
}
}  // namespace

std::string prettyJson(const nlohmann::ordered_json& value) {
  std::string out;
  appendPretty(out, value, 0);
  return out + "\n";
}

std::string fixed(double value, int decimals) { return text::fixed(value, decimals); }

template <class Scalar> nlohmann::ordered_json jsonDiagnostics(const BasisDiagnostics<Scalar>& d) {
  return {{"det", jsonNumber(d.det)},
          {"axis_lengths", jsonVector(d.axisLengths)},
          {"axis_angles_deg", {{"xy", jsonNumber(d.angleXYDeg)}, {"yz", jsonNumber(d.angleYZDeg)}, {"zx", jsonNumber(d.angleZXDeg)}}},
          {"skew_deg", {{"xy", jsonNumber(d.skewXYDeg)}, {"yz", jsonNumber(d.skewYZDeg)}, {"zx", jsonNumber(d.skewZXDeg)}}}};
}

template nlohmann::ordered_json jsonDiagnostics(const BasisDiagnostics<float>& d);
template nlohmann::ordered_json jsonDiagnostics(const BasisDiagnostics<double>& d);

std::string textDiagnostics(const BasisDiagnostics<float>& d) {
  return "det " + fixed(d.det) + "   axis lengths " + fixed(d.axisLengths.x) + " " + fixed(d.axisLengths.y) + " " +
         fixed(d.axisLengths.z) + "   angles xy " + fixed(d.angleXYDeg, 3) + " yz " + fixed(d.angleYZDeg, 3) + " zx " +
         fixed(d.angleZXDeg, 3) + " deg   skew xy " + fixed(d.skewXYDeg, 3) + " deg";
}

}  // namespace skewlab::cli
