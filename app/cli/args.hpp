#pragma once
// Command-line plumbing shared by every subcommand: strict number and size parsing, the two error
// kinds and the one mapping of exceptions to exit codes. Flags are defined on cli::Parser
// (parser.hpp). What it does NOT do: know any subcommand's flags.
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::cli {

/// A wrong flag or value: exit code 2, one line, and a pointer to --help.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input data (an unreadable or invalid scene file, an unwritable output): exit code 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitInputError = 1;
inline constexpr int kExitUsage = 2;
/// Any other exception (a bug, or std::bad_alloc): EX_SOFTWARE of BSD's sysexits.h.
inline constexpr int kExitInternalError = 70;

/// Runs `body` and returns its exit code, or maps what it throws to one, printing one line on stderr:
///   UsageError     -> "WHERE: what (see 'WHERE --help')", kExitUsage (2);
///   InputError     -> "skewlab: what", kExitInputError (1);
///   anything else  -> "skewlab: internal error: what", kExitInternalError (70).
/// `where` names the command as typed ("skewlab", "skewlab render"). Never throws.
/// The one home of this mapping: the skewlab dispatcher and skewlab_gui_dev both go through it.
int runMappingErrors(std::string_view where, const std::function<int()>& body);

/// The whole string as a finite number ("1e-3", "-2", "0x1p-3" are fine; "1,5", "nan", "" are not).
/// `what` names the value in the error message.
double parseNumber(std::string_view text, std::string_view what);

/// The whole string as an integer in [lo, hi].
long long parseInteger(std::string_view text, std::string_view what, long long lo, long long hi);

/// A WxH image or window size, each side in [kMinImageSide, kMaxImageSide].
struct ImageSize {
  int width = 0;
  int height = 0;
};
/// Below 64 the app's panels cannot be laid out; above 2^16 no GL implementation has a viewport.
/// The real ceiling is the driver's (GL_MAX_VIEWPORT_DIMS, GL_MAX_RENDERBUFFER_SIZE), checked
/// when rendering, where a too-large size is an input error (exit 1), not a usage error.
inline constexpr int kMinImageSide = 64;
inline constexpr int kMaxImageSide = 1 << 16;

/// Parses "WxH" (e.g. "1280x720") given to `flag` (e.g. "--size"). Throws UsageError
/// "FLAG \"TEXT\": expected WxH, e.g. 1280x720" without an 'x', and parseInteger's
/// "FLAG width/height: ... is out of range [64, 65536]" for a side outside the range.
/// The one size parser of the CLI: `skewlab render --size` and `skewlab app --size` use it.
ImageSize parseImageSize(std::string_view text, std::string_view flag);

/// Comma-separated numbers ("2,1,1").
std::vector<double> parseNumberList(std::string_view text, std::string_view what);

/// Splits on a delimiter, keeping empty fields.
std::vector<std::string_view> split(std::string_view text, char delimiter);

/// Trims ASCII white space.
std::string_view trim(std::string_view text);

}  // namespace skewlab::cli
