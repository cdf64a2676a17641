// sg/core/error.hpp: the engine's one table of error codes, and the exception that carries them.
//
// Every failure the engine reports is an sg::Error: a code from the table below and a message that
// names what went wrong and where, in the form "Class::method(): what went wrong". Tests assert on
// the exact message, so keep messages stable and specific. What a user wrote (a name, a key, a
// word of a script) goes into a message through printable(), usually quoted ('Sunn').
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace sg {

// One row per kind of failure. Add new codes at the end; the numbers are part of the CLI output.
#define SG_ERROR_CODES(X)                                                \
    X(InvalidArgument, "invalid argument")                               \
    X(NonFinite, "value is NaN or infinite")                             \
    X(ZeroVector, "zero-length vector")                                  \
    X(StaleHandle, "handle refers to a destroyed or never-created node") \
    X(HierarchyCycle, "reparenting would create a cycle")                \
    X(NotFound, "no such object")                                        \
    X(OutOfRange, "index out of range")                                  \
    X(NotDecomposable, "matrix is not a translation-rotation-scale")     \
    X(ParseError, "malformed input")                                     \
    X(IoError, "file could not be read or written")                      \
    X(Unsupported, "feature not supported")

enum class ErrorCode : int {
#define SG_ERROR_ENUM(name, text) name,
    SG_ERROR_CODES(SG_ERROR_ENUM)
#undef SG_ERROR_ENUM
};

// "InvalidArgument", ...: the code's name as it appears in the table.
std::string_view errorCodeName(ErrorCode code);
// "invalid argument", ...: the code's one-line meaning.
std::string_view errorCodeDescription(ErrorCode code);

// `text` with every byte that could cut, garble or hide part of a message written as \xHH: the
// control characters (0x00..0x1f, 0x7f, and the C1 controls U+0080..U+009F as their two UTF-8
// bytes), bytes that are not part of well-formed UTF-8, and the invisible format characters
// (zero-width spaces, direction marks, overrides and isolates, the byte order mark U+FEFF) as
// their three bytes; the rest as it is. A raw NUL would end the message wherever what() is read
// as a C string, an ESC would drive the terminal it is shown on, a stray byte >= 0x80 turns into
// mojibake or breaks JSON that carries the message, and a direction override makes a quoted word
// read as another.
std::string printable(std::string_view text);

class Error : public std::runtime_error {
  public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const noexcept { return code_; }

  private:
    ErrorCode code_;
};

}  // namespace sg
