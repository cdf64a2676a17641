// sg rotation: converts rotations between representations, one JSON object per line.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "arguments.hpp"
#include "commands.hpp"
#include "json_line_writer.hpp"
#include "line_reader.hpp"
#include "request_line.hpp"
#include "rotation_request.hpp"
#include "sg/core/error.hpp"
#include "tool_output.hpp"

namespace sg::tool {
namespace {

constexpr std::string_view kHelp =
    R"(usage: sg rotation [--digits N] < requests.jsonl > responses.jsonl

Reads JSON Lines on stdin and writes one JSON object per request line, in order. Blank lines are
skipped. Answers are flushed whenever the tool waits for more input, so a program can send one
line through a pipe and read its answer before sending the next.

  --digits N      round every number of the answers to N decimal places, 0..17 (default: each
                  the shortest text that reads back as the computed double, which shows
                  rounding noise: Unity's (30, 0, 0) comes back as "unity"
                  [30.000000000000004, 0.0, 0.0], with --digits 6 as [30.0, 0.0, 0.0]).
                  Trailing zeros are dropped (one is kept after the point), and what rounds to
                  0 is 0, never -0. Rounding comes last: an angle just below 360 or 180 may
                  show as 360.0 or 180.0. Ids are not rounded. Also --digits=N.

Exit status: 0 every line answered, 1 a line failed (its error is in the output) or stdin could
not be read (a folder, say) or stdout not written, 2 usage error.

Limits, each an error for that line: a line longer than 1048576 bytes (1 MiB, not counting its
newline), arrays and objects nested more than 64 deep (the line's object counts as one), a NUL
byte, a key given twice in one object, and a key not listed below (keys are case-sensitive).
An angle ("euler" and "unity" angles, the "axis_angle" angle, a "rotvec"'s length) may be at
most 1e9 degrees, or 17453292.519943297 radians: a double holds a typed angle only to the spacing
of doubles there, 1.2e-7 degrees at 1e9 and 2 degrees at 1e16, so beyond it the digits that set
the rotation are lost (1e300 degrees would give the identity; 10^300 is 280 past a whole turn).

Request:
  {"id": any, "from": FORM, "value": VALUE, "to": [TARGET, ...],
   "order": "ZXY", "frame": "extrinsic", "unit": "deg"}
  FORM and its VALUE:
    "euler"       [a0, a1, a2]: angles in the order of "order"'s axis sequence, in "unit"
    "unity"       [x, y, z]: degrees, as Unity's Quaternion.Euler(x, y, z) and scene files'
                  "euler" take them: extrinsic ZXY (z, x, y), R = Ry(y) Rx(x) Rz(z)
    "quat"        [x, y, z, w], normalized: refused as zero-length when x*x + y*y + z*z + w*w
                  is below 2.2250738585072014e-308, the smallest normal double (about
                  |q| < 1.5e-154)
    "matrix"      three rows [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]]: a rotation
                  (orthonormal within 1e-6, determinant +1)
    "axis_angle"  {"axis": [x, y, z], "angle": a}: any non-zero axis, angle in "unit"; no other
                  keys
    "rotvec"      [x, y, z]: axis times angle, radians
  "order" (default "ZXY"), "frame" ("extrinsic" default, or "intrinsic") apply to "euler";
  "unit" ("deg" default, or "rad") applies to "euler" and "axis_angle". Given with another
  form, each is an error (it would be ignored: a "rotvec" is in radians, "unity" in degrees in
  Unity's order).
  TARGET: "quat", "matrix", "axis_angle", "rotvec", "unity", or "euler:ORDER:FRAME:UNIT" where
  each part after "euler" may be left out from the right ("euler" = "euler:ZXY:extrinsic:deg").
  Orders: XYZ XZY YXZ YZX ZXY ZYX (Tait-Bryan), XYX XZX YXY YZY ZXZ ZYZ (proper Euler).
  Forms, targets, orders, frames and units may be written in any case ("Quat",
  "euler:xyz:Intrinsic:RAD"), as scene files take orders and frames; keys may not.
  Extrinsic ZXY (a, b, c) turns a about Z, then b about the fixed X, then c about the fixed Y:
  R = Ry(c) Rx(b) Rz(a). That is Unity's Quaternion.Euler(b, c, a), which "unity" takes and
  gives as (b, c, a). Intrinsic turns about the moving axes: intrinsic ZXY (a, b, c) =
  Rz(a) Rx(b) Ry(c).

Response: the "id" echoed (null when absent; a number as written, -0 as 0; an array or object
with integers beyond 64 bits as doubles), then one key per target, spelled as requested:
  "quat" [x, y, z, w] with w >= 0; "matrix" three rows; "axis_angle" {"axis": [..], "angle":
  radians in [0, pi]}; "rotvec" radians; "euler:..." angles in that order, frame and unit:
  Tait-Bryan middle angle in [-90, 90] degrees, proper Euler middle in [0, 180], the others in
  [-180, 180]; at gimbal lock the third angle is 0. "unity" [x, y, z] as Unity's eulerAngles:
  degrees, each in [0, 360); at gimbal lock (x = 90 or 270) y is 0 and z carries the turn.
A bad line gets {"id": ..., "error": "..."} naming the field (also for a NaN, Infinity or a
number beyond a double, which JSON does not have, and for one that is not 0 but would read as
0, 1e-400), and the tool goes on. Its id is null when the line was refused before its id had
been read (a syntax error before it, or a NUL byte before or inside it, say).

Example:
  echo '{"id": 1, "from": "euler", "value": [45, 30, 60], "to": ["quat", "euler:XYZ:intrinsic"]}' \
    | sg rotation
  echo '{"id": 2, "from": "unity", "value": [30, 60, 45], "to": ["quat", "unity"]}' | sg rotation
)";

// The longest request line, without its newline.
constexpr std::size_t kMaxLineBytes = std::size_t(1) << 20;
static_assert(kMaxLineBytes == 1048576 && kMaxRequestDepth == 64 && kMaxAngleDegrees == 1e9,
              "kHelp states these caps");

static_assert(JsonLineWriter::kMaxDecimals == 17, "kHelp states the --digits range");

struct Options {
    std::optional<int> digits;  // --digits; the requests come on stdin
};

// As every subcommand reads its arguments (printHelpIfAsked() has answered -h and --help
// wherever they are): an option is refused as theirs are ("unknown option '--fast'", "--help
// takes no value ('x')"), and sg rotation takes no argument but its options.
Options parseArguments(Arguments args) {
    Options options;
    ArgumentReader in(args);
    while (in.next()) {
        if (in.is("--digits")) {
            const std::string_view text = in.value();
            const auto digits = parseWhole(text, 0, JsonLineWriter::kMaxDecimals);
            if (!digits) {
                throw Error(ErrorCode::InvalidArgument,
                            "--digits wants a whole number of decimal places in 0.." +
                                std::to_string(JsonLineWriter::kMaxDecimals) + ", not '" +
                                std::string(text) + "'");
            }
            options.digits = int(*digits);
            continue;
        }
        if (in.isOption())
            in.rejectOption();
        throw Error(ErrorCode::InvalidArgument,
                    "unknown argument '" + std::string(in.name()) + "'");
    }
    return options;
}

int answerRequests(const Options& options) {
    struct stat info {};
    if (fstat(STDIN_FILENO, &info) == 0 && S_ISDIR(info.st_mode)) {
        reportError("rotation", "standard input is a directory, not JSON Lines");
        return 1;
    }
    bool anyFailed = false;
    LineReader in(STDIN_FILENO, kMaxLineBytes, [] { return flushStandardOutput("rotation"); });
    std::string line;
    for (LineReader::Status status; (status = in.next(line)) != LineReader::Status::End;) {
        if (status == LineReader::Status::Failed) {
            if (in.errorNumber() != 0) {  // else writing failed, and that has been reported
                reportError("rotation", std::string("cannot read standard input (") +
                                            std::strerror(in.errorNumber()) + ")");
            }
            return 1;
        }
        if (status == LineReader::Status::Line &&
            line.find_first_not_of(" \t\r") == std::string::npos)
            continue;
        RotationResponse response =
            status == LineReader::Status::TooLong
                ? rotationErrorResponse("null", "line is longer than " +
                                                    std::to_string(kMaxLineBytes) +
                                                    " bytes (the cap; see sg rotation --help)")
                : answerRotationRequest(line, options.digits);
        anyFailed = anyFailed || response.failed;
        response.json += '\n';
        writeStandardOutput(response.json);  // the reader's flush callback reports a failure
    }
    return anyFailed ? 1 : 0;
}

}  // namespace

int runRotation(Arguments args) {
    return runSubcommand("rotation", args, kHelp, parseArguments,
                         [](const Options& options) { return answerRequests(options); });
}

}  // namespace sg::tool
