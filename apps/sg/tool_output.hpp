// apps/sg/tool_output.hpp: what every sg subcommand prints, and the check that it got out.
//
// Messages go to stderr as "sg <command>: <message>", with control characters (ESC, NUL, ...)
// shown as \xHH, so that bytes from a user's file can neither garble nor drive the terminal.
// Standard output is flushed and checked at the end of every command (main.cpp), and along the
// way by commands that stream: a full disk or a closed pipe is an error, not a silent success.
#pragma once

#include <string>
#include <string_view>

namespace sg::tool {

// `text` with the bytes 0x00..0x1f and 0x7f written as \xHH (a tab too); the rest, UTF-8
// included, as it is.
std::string printable(std::string_view text);

// Prints "sg <command>: <message>\n" to stderr, the message through printable().
void reportError(std::string_view command, std::string_view message);

// Flushes stdout. False when that or an earlier write to it failed; the first failure is then
// reported once, as "sg <command>: cannot write standard output (No space left on device)".
bool flushStandardOutput(std::string_view command);

}  // namespace sg::tool
