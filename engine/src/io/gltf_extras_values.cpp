// The values of the JSON that tinygltf keeps as tinygltf::Value: everything under an "extras" or
// an "extensions" key, at any level (tinygltf parses both on every object it reads, and keeps
// extensions it does not know whole). Counted on the parsed document, before tinygltf sees it:
// each costs far more there than in the document (kMaxGltfExtrasValues).
#include "io/gltf_extras_values.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sg::gltf {
namespace {

using json::Json;

class ExtrasCounter {
  public:
    ExtrasCounter(std::size_t limit, const Context& context) : limit_(limit), context_(context) {}

    // Depth-first, in file order; the document's nesting is capped (kMaxGltfJsonDepth), so the
    // recursion is too. `counting`: inside extras or extensions.
    void walk(const Json& value, bool counting) {
        if (counting)
            count();
        if (value.is_object()) {
            for (const auto& [key, member] : value.get_ref<const Json::object_t&>()) {
                path_.push_back({&key, 0});
                walk(member, counting || key == "extras" || key == "extensions");
                path_.pop_back();
            }
        } else if (value.is_array()) {
            const auto& elements = value.get_ref<const Json::array_t&>();
            for (std::size_t i = 0; i < elements.size(); ++i) {
                path_.push_back({nullptr, i});
                walk(elements[i], counting);
                path_.pop_back();
            }
        }
    }

  private:
    void count() {
        if (counted_ == limit_) {
            std::string pointer;
            for (const Token& token : path_)
                pointer += "/" + (token.key ? json::escapePointerToken(*token.key)
                                            : std::to_string(token.index));
            context_.fail(pointer, "more values in extras and extensions than the limit of " +
                                       str(limit_) + " (tinygltf keeps each as a tinygltf::Value)");
        }
        ++counted_;
    }

    const std::size_t limit_;
    const Context& context_;
    std::size_t counted_ = 0;
    struct Token {
        const std::string* key;  // a member's key, or null for an array's element `index`
        std::size_t index;
    };
    std::vector<Token> path_;  // down to the value being walked (the pointer, made for a message)
};

}  // namespace

void checkExtrasValues(const json::Json& document, std::size_t limit, const Context& context) {
    ExtrasCounter(limit, context).walk(document, false);
}

}  // namespace sg::gltf
