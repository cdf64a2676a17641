#include "sg/io/regular_file.hpp"

#include <string>
#include <system_error>

#include "core/in_quotes.hpp"
#include "sg/core/error.hpp"

namespace sg {
namespace {

std::string_view kindOf(std::filesystem::file_type type) {
    switch (type) {
        case std::filesystem::file_type::directory:
            return " (a directory)";
        case std::filesystem::file_type::fifo:
            return " (a named pipe)";
        case std::filesystem::file_type::socket:
            return " (a socket)";
        case std::filesystem::file_type::character:
            return " (a character device)";
        case std::filesystem::file_type::block:
            return " (a block device)";
        default:
            return "";
    }
}

}  // namespace

void requireRegularFile(const std::filesystem::path& path, std::string_view function) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    // A status that could not be read (no such file, no permission) is left to open(), whose
    // error names the reason as every loader already reports it.
    if (error || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status))
        return;
    std::string message(function);
    if (!message.empty())
        message += ": ";
    message += inQuotes(path.string()) + ": not a regular file";
    message += kindOf(status.type());
    throw Error(ErrorCode::IoError, message);
}

}  // namespace sg
