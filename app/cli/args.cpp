#include "cli/args.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>

namespace skewlab::cli {

int runMappingErrors(std::string_view where, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << where << ": " << e.what() << " (see '" << where << " --help')\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "skewlab: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "skewlab: internal error: " << e.what() << "\n";
    return kExitInternalError;
  } catch (...) {
    std::cerr << "skewlab: internal error: an exception that is not a std::exception\n";
    return kExitInternalError;
  }
}

ImageSize parseImageSize(std::string_view text, std::string_view flag) {
  const auto x = text.find('x');
  if (x == std::string_view::npos)
    throw UsageError(std::string(flag) + " \"" + std::string(text) + "\": expected WxH, e.g. 1280x720");
  const std::string name(flag);
  return {static_cast<int>(parseInteger(text.substr(0, x), name + " width", kMinImageSide, kMaxImageSide)),
          static_cast<int>(parseInteger(text.substr(x + 1), name + " height", kMinImageSide, kMaxImageSide))};
}

std::string_view trim(std::string_view text) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

double parseNumber(std::string_view text, std::string_view what) {
  const std::string s(trim(text));
  if (s.empty()) throw UsageError(std::string(what) + ": expected a number, got nothing");
  // strtod accepts "nan", "inf" and leading space; reject those explicitly.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E' ||
          c == 'x' || c == 'X' || c == 'p' || c == 'P' || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F')))
      throw UsageError(std::string(what) + ": \"" + s + "\" is not a number");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) throw UsageError(std::string(what) + ": \"" + s + "\" is not a number");
  // Underflow to a denormal or zero is still a number (the decomposition tests use them); overflow is not.
  if (!std::isfinite(v)) throw UsageError(std::string(what) + ": \"" + s + "\" is out of range");
  return v;
}

long long parseInteger(std::string_view text, std::string_view what, long long lo, long long hi) {
  const std::string s(trim(text));
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw UsageError(std::string(what) + ": \"" + s + "\" is not an integer");
  if (v < lo || v > hi)
    throw UsageError(std::string(what) + ": " + s + " is out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

std::vector<std::string_view> split(std::string_view text, char delimiter) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(delimiter, start);
    if (at == std::string_view::npos) {
      out.push_back(text.substr(start));
      return out;
    }
    out.push_back(text.substr(start, at - start));
    start = at + 1;
  }
}

std::vector<double> parseNumberList(std::string_view text, std::string_view what) {
  std::vector<double> out;
  for (std::string_view part : split(text, ',')) out.push_back(parseNumber(part, what));
  return out;
}

}  // namespace skewlab::cli
