#include "sg/core/error.hpp"

namespace sg {
namespace {

// The length of the well-formed UTF-8 sequence (Unicode's table 3-7) at the start of `text`,
// or 0 when it starts with none: no overlong forms, surrogates or code points past U+10FFFF.
std::size_t utf8SequenceLength(std::string_view text) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const auto within = [&](std::size_t i, unsigned lo, unsigned hi) {
        return i < text.size() && byte(i) >= lo && byte(i) <= hi;
    };
    const unsigned lead = byte(0);
    if (lead < 0x80)
        return 1;
    if (lead >= 0xc2 && lead <= 0xdf)
        return within(1, 0x80, 0xbf) ? 2 : 0;
    if (lead >= 0xe0 && lead <= 0xef) {
        const unsigned lo = lead == 0xe0 ? 0xa0 : 0x80;
        const unsigned hi = lead == 0xed ? 0x9f : 0xbf;
        return within(1, lo, hi) && within(2, 0x80, 0xbf) ? 3 : 0;
    }
    if (lead >= 0xf0 && lead <= 0xf4) {
        const unsigned lo = lead == 0xf0 ? 0x90 : 0x80;
        const unsigned hi = lead == 0xf4 ? 0x8f : 0xbf;
        return within(1, lo, hi) && within(2, 0x80, 0xbf) && within(3, 0x80, 0xbf) ? 4 : 0;
    }
    return 0;
}

// Code points that show as nothing, or reorder what follows, in a terminal: U+200B..U+200F (zero
// width spaces and joiners, direction marks), U+2028..U+202E (line and paragraph separators,
// direction embeddings and overrides), U+2060..U+2064 (word joiner, invisible operators),
// U+2066..U+2069 (direction isolates) and U+FEFF (the byte order mark). A quoted word holding one
// would look like another word.
bool invisible(std::string_view sequence) {
    if (sequence.size() != 3)
        return false;
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(sequence[i]); };
    if (byte(0) == 0xef)
        return byte(1) == 0xbb && byte(2) == 0xbf;
    if (byte(0) != 0xe2)
        return false;
    return (byte(1) == 0x80 &&
            ((byte(2) >= 0x8b && byte(2) <= 0x8f) || (byte(2) >= 0xa8 && byte(2) <= 0xae))) ||
           (byte(1) == 0x81 &&
            ((byte(2) >= 0xa0 && byte(2) <= 0xa4) || (byte(2) >= 0xa6 && byte(2) <= 0xa9)));
}

void appendEscaped(std::string& out, unsigned char byte) {
    constexpr char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 0xf];
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    while (!text.empty()) {
        const std::size_t length = utf8SequenceLength(text);
        const auto lead = static_cast<unsigned char>(text[0]);
        const bool control =
            (length == 1 && (lead < 0x20 || lead == 0x7f)) ||
            (length == 2 && lead == 0xc2 && static_cast<unsigned char>(text[1]) < 0xa0);  // C1
        // A byte that starts no sequence is escaped alone: the next one may start a good one.
        const std::size_t taken = length == 0 ? 1 : length;
        if (length == 0 || control || invisible(text.substr(0, length))) {
            for (const char c : text.substr(0, taken))
                appendEscaped(out, static_cast<unsigned char>(c));
        } else {
            out.append(text.substr(0, taken));
        }
        text.remove_prefix(taken);
    }
    return out;
}

std::string_view errorCodeName(ErrorCode code) {
    switch (code) {
#define SG_ERROR_NAME(name, text) \
    case ErrorCode::name:         \
        return #name;
        SG_ERROR_CODES(SG_ERROR_NAME)
#undef SG_ERROR_NAME
    }
    return "Unknown";
}

std::string_view errorCodeDescription(ErrorCode code) {
    switch (code) {
#define SG_ERROR_TEXT(name, text) \
    case ErrorCode::name:         \
        return text;
        SG_ERROR_CODES(SG_ERROR_TEXT)
#undef SG_ERROR_TEXT
    }
    return "unknown error";
}

}  // namespace sg
