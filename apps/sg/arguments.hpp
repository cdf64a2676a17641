// apps/sg/arguments.hpp: the option syntax of the sg subcommands, read one argument at a time.
//
// Options are `--name value` or `--name=value` (long options), `-o value` (short ones);
// anything else that does not start with '-' is positional. A lone "-" is positional too (the
// usual name for stdin/stdout). Usage mistakes throw sg::Error(InvalidArgument) with a message
// meant to be printed after "sg <command>: " and followed by "(see sg <command> --help)".
//
//     ArgumentReader in(args);
//     while (in.next()) {
//         if (in.is("--time")) time = parseSeconds(in.name(), in.value(), true);
//         else if (in.isOption()) in.rejectOption();
//         else scene = in.name();
//     }
#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "sg/core/error.hpp"

#include "commands.hpp"

namespace sg::tool {

class ArgumentReader {
  public:
    explicit ArgumentReader(Arguments args) : args_(args) {}

    // Moves to the next argument; false when there are none left.
    bool next();
    // The current argument without any "=value": "--time", "-o", "scene.json".
    std::string_view name() const { return name_; }
    bool is(std::string_view option) const { return name_ == option; }
    bool isOption() const { return name_.size() > 1 && name_.starts_with('-'); }
    // The option's value: the text after '=', else the next argument (consumed). Throws
    // "--time needs a value" when there is none.
    std::string_view value();
    // Throws "unknown option '--fast'".
    [[noreturn]] void rejectOption() const;
    // The current argument as the one positional `what` ("scene file") a command takes: into
    // `file`, with `taken` set; a second one throws "too many arguments ('b.json'): give one
    // scene file".
    void takeOnly(std::string& file, bool& taken, std::string_view what) const;

  private:
    Arguments args_;
    std::size_t index_ = 0;  // of the next argument
    std::string_view name_;
    std::optional<std::string_view> inlineValue_;
};

// A decimal number, finite and >= 0 (or > 0 without zeroAllowed), of `unit`. Throws
// "--time wants a number of seconds >= 0, not 'soon'" (unit "seconds").
double parseAmount(std::string_view option, std::string_view text, bool zeroAllowed,
                   std::string_view unit);
inline double parseSeconds(std::string_view option, std::string_view text, bool zeroAllowed) {
    return parseAmount(option, text, zeroAllowed, "seconds");
}

// A whole decimal number within [lo, hi], the whole text; nullopt otherwise.
std::optional<long long> parseWhole(std::string_view text, long long lo, long long hi);

// "WIDTHxHEIGHT", each 1..kMaxImageDimension and within the pixel cap. Throws "--size wants
// WIDTHxHEIGHT, each 1..16384 (e.g. 1280x720), not '12'".
struct PixelSize {
    int width = 0;
    int height = 0;
};
PixelSize parsePixelSize(std::string_view text);

// The subcommands' common opening. True when --help or -h is among the arguments: `help` has
// then been printed to stdout and the command should return 0.
bool printHelpIfAsked(Arguments args, std::string_view help);

// Runs parse(args); a usage error (sg::Error) is printed as "sg <command>: <message> (see sg
// <command> --help)" and gives nullopt, for the command to return its usage status (2).
template <typename Parse>
auto parseOrReport(std::string_view command, Arguments args, Parse&& parse)
    -> std::optional<decltype(parse(args))> {
    try {
        return parse(args);
    } catch (const Error& e) {
        std::fprintf(stderr, "sg %.*s: %s (see sg %.*s --help)\n", int(command.size()),
                     command.data(), e.what(), int(command.size()), command.data());
        return std::nullopt;
    }
}

}  // namespace sg::tool
