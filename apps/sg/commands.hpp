// The sg tool's subcommands. Each lives in its own file and is listed in main.cpp's table.
// A command gets its arguments after the subcommand name and returns the process exit status.
#pragma once

#include <span>
#include <string_view>

namespace sg::tool {

using Arguments = std::span<const std::string_view>;

int runRotation(Arguments args);
int runDiff(Arguments args);
int runDump(Arguments args);
int runRender(Arguments args);
int runValidate(Arguments args);
int runExport(Arguments args);

}  // namespace sg::tool
