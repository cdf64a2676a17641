// glTF materials, textures, samplers and images to sg::Material. Images are checked by their
// bytes (PNG or JPEG signature, dimensions within sg's image caps, read from the header before
// anything is allocated) and decoded to RGBA8 once, shared by every texture that uses them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <stb_image.h>

#include "io/gltf_prepare.hpp"
#include "io/gltf_validate.hpp"
#include "io/png_chunks.hpp"
#include "io/png_decode.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/io/image.hpp"

namespace sg::gltf {
namespace {

constexpr std::uint8_t kPngSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr std::uint8_t kJpegSignature[] = {0xFF, 0xD8, 0xFF};

bool startsWith(std::span<const std::uint8_t> bytes, std::span<const std::uint8_t> signature) {
    return bytes.size() >= signature.size() &&
           std::memcmp(bytes.data(), signature.data(), signature.size()) == 0;
}

std::span<const std::uint8_t> imageBytes(const ParsedGltf& parsed, std::size_t i) {
    const tinygltf::Image& image = parsed.model.images[i];
    if (image.bufferView < 0)
        return parsed.imageBytes[i];
    const tinygltf::BufferView& view = parsed.model.bufferViews[std::size_t(image.bufferView)];
    return bufferBytes(parsed, std::size_t(view.buffer)).subspan(view.byteOffset, view.byteLength);
}

// Signature and header only: nothing is allocated for the pixels yet. Returns the pixel count.
std::size_t checkImageHeader(std::span<const std::uint8_t> bytes, const std::string& at,
                             const Context& context) {
    if (bytes.empty())
        context.fail(at, "image has no bytes");
    if (!startsWith(bytes, kPngSignature) && !startsWith(bytes, kJpegSignature))
        context.fail(at, "image is neither PNG nor JPEG (by its first bytes)");
    if (bytes.size() > std::size_t(INT32_MAX))
        context.fail(at, "image is larger than 2 GiB");
    const auto checkCap = [&](std::uint64_t width, std::uint64_t height) {
        if (width < 1 || height < 1 || width > std::uint64_t(kMaxImageDimension) ||
            height > std::uint64_t(kMaxImageDimension) || width * height > kMaxImagePixels) {
            context.fail(at, "image of " + std::to_string(width) + "x" + std::to_string(height) +
                                 " pixels exceeds the cap (" + std::to_string(kMaxImageDimension) +
                                 " a side, " + str(kMaxImagePixels) + " pixels)");
        }
    };
    // A PNG's size from its IHDR chunk first: stb_image refuses one past its own limits (about
    // 2^30 bytes of pixels) as "unknown image type", which would hide that it is too large. A
    // zero side is left to stb, which calls the header corrupt.
    if (const std::optional<PngSize> size = pngHeaderSize(bytes);
        size && size->width > 0 && size->height > 0)
        checkCap(size->width, size->height);
    int width = 0;
    int height = 0;
    int channels = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels))
        context.fail(at, "corrupt image header (" + stbFailureReason() + ")");
    checkCap(std::uint64_t(std::max(width, 0)), std::uint64_t(std::max(height, 0)));
    return std::size_t(width) * std::size_t(height);
}

// The images some material's texture slot shows (the ones decoded).
std::vector<char> usedImages(const tinygltf::Model& model) {
    std::vector<char> used(model.images.size(), 0);
    // texCoord is not looked at: KHR_texture_transform may change it.
    const auto use = [&](int index) {
        if (index < 0 || std::size_t(index) >= model.textures.size())
            return;
        const int source = model.textures[std::size_t(index)].source;
        if (source >= 0 && std::size_t(source) < used.size())
            used[std::size_t(source)] = 1;
    };
    for (const tinygltf::Material& m : model.materials) {
        const auto& pbr = m.pbrMetallicRoughness;
        use(pbr.baseColorTexture.index);
        use(pbr.metallicRoughnessTexture.index);
        use(m.normalTexture.index);
        use(m.occlusionTexture.index);
        use(m.emissiveTexture.index);
    }
    return used;
}

std::shared_ptr<const Image> decodeImage(const ParsedGltf& parsed, std::size_t i,
                                         const Context& context) {
    const std::string at = ptr("images", i);
    const std::span<const std::uint8_t> bytes = imageBytes(parsed, i);
    // A PNG gets every check sg's own PNG reading makes: stb alone skips the CRCs and decodes a
    // palette index past a short palette as whatever its palette array held before.
    if (startsWith(bytes, kPngSignature)) {
        return std::make_shared<const Image>(
            decodePngChecked(bytes, context.source + ": " + json::displayPointer(at)));
    }
    const int length = int(bytes.size());  // checked by checkImageHeader
    int width = 0;
    int height = 0;
    int channels = 0;
    stbi_set_flip_vertically_on_load_thread(0);  // glTF's first row is the top one, as ours
    clearStbFailureReason();
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4),
        stbi_image_free);
    if (!pixels) {
        const std::string reason = stbDecodeFailureReason();
        if (reason == "outofmem")
            context.fail(at, "out of memory decoding the image of " + std::to_string(width) + "x" +
                                 std::to_string(height) + " pixels");
        context.fail(at, "corrupt image (" + reason + ")");
    }
    auto image = std::make_shared<Image>();
    image->width = width;
    image->height = height;
    image->pixels.assign(pixels.get(), pixels.get() + std::size_t(width) * std::size_t(height) * 4);
    return image;
}

TextureFilter filter(int value, TextureFilter fallback) {
    switch (value) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
            return TextureFilter::Nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR:
            return TextureFilter::Linear;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            return TextureFilter::NearestMipmapNearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            return TextureFilter::LinearMipmapNearest;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
            return TextureFilter::NearestMipmapLinear;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
            return TextureFilter::LinearMipmapLinear;
        default:
            return fallback;
    }
}

TextureWrap wrap(int value) {
    switch (value) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return TextureWrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return TextureWrap::MirroredRepeat;
        default:
            return TextureWrap::Repeat;
    }
}

class MaterialBuilder {
  public:
    MaterialBuilder(const ParsedGltf& parsed, const Context& context)
        : parsed_(parsed), model_(parsed.model), context_(context) {
        // Every image is checked, used or not, so that a broken file is refused as a whole;
        // only used ones are decoded (in texture()).
        std::vector<std::size_t> pixels(model_.images.size(), 0);
        for (std::size_t i = 0; i < model_.images.size(); ++i)
            pixels[i] = checkImageHeader(imageBytes(parsed_, i), ptr("images", i), context_);
        // The images decoded in all, from their headers, before any is decoded.
        const std::vector<char> used = usedImages(model_);
        std::size_t total = 0;
        for (std::size_t i = 0; i < model_.images.size(); ++i) {
            total += used[i] ? pixels[i] : 0;  // each at most kMaxImagePixels: no overflow
            if (total > kMaxGltfImagePixels) {
                context_.fail(ptr("images", i),
                              "the images the materials use come to " + str(total) +
                                  " pixels with this one, which exceeds the model's budget of " +
                                  str(kMaxGltfImagePixels) + " pixels");
            }
        }
    }

    std::shared_ptr<const Material> material(std::size_t i) {
        const tinygltf::Material& source = model_.materials[i];
        const auto& pbr = source.pbrMetallicRoughness;
        const std::string at = ptr("materials", i);
        auto m = std::make_shared<Material>();
        m->name = source.name;
        for (std::size_t c = 0; c < pbr.baseColorFactor.size() && c < 4; ++c)
            m->baseColorFactor[int(c)] = float(pbr.baseColorFactor[c]);
        m->metallicFactor = float(pbr.metallicFactor);
        m->roughnessFactor = float(pbr.roughnessFactor);
        for (std::size_t c = 0; c < source.emissiveFactor.size() && c < 3; ++c)
            m->emissiveFactor[int(c)] = float(source.emissiveFactor[c]);
        m->baseColorTexture =
            slot(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                 pbr.baseColorTexture.extensions, at + "/pbrMetallicRoughness/baseColorTexture");
        m->metallicRoughnessTexture =
            slot(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                 pbr.metallicRoughnessTexture.extensions,
                 at + "/pbrMetallicRoughness/metallicRoughnessTexture");
        m->normalTexture = slot(source.normalTexture.index, source.normalTexture.texCoord,
                                source.normalTexture.extensions, at + "/normalTexture");
        m->normalTexture.scale = float(source.normalTexture.scale);
        m->occlusionTexture = slot(source.occlusionTexture.index, source.occlusionTexture.texCoord,
                                   source.occlusionTexture.extensions, at + "/occlusionTexture");
        m->occlusionTexture.scale = float(source.occlusionTexture.strength);
        m->emissiveTexture = slot(source.emissiveTexture.index, source.emissiveTexture.texCoord,
                                  source.emissiveTexture.extensions, at + "/emissiveTexture");
        m->alphaMode = source.alphaMode == "MASK"    ? AlphaMode::Mask
                       : source.alphaMode == "BLEND" ? AlphaMode::Blend
                                                     : AlphaMode::Opaque;
        m->alphaCutoff = float(source.alphaCutoff);
        m->doubleSided = source.doubleSided;
        m->unlit = source.extensions.count("KHR_materials_unlit") != 0;
        return m;
    }

  private:
    float number(const tinygltf::Value& value, const std::string& at) const {
        if (!value.IsNumber())
            context_.fail(at, "expected a number");
        const double v = value.GetNumberAsDouble();
        if (!json::fitsFloat(v))
            context_.fail(at, "number is not finite as a float");
        return float(v);
    }
    glm::vec2 vec2(const tinygltf::Value& value, const std::string& at) const {
        if (!value.IsArray() || value.ArrayLen() != 2)
            context_.fail(at, "expected 2 numbers");
        return {number(value.Get(0), at + "/0"), number(value.Get(1), at + "/1")};
    }

    TextureSlot slot(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                     const std::string& at) {
        TextureSlot out;
        if (index < 0)
            return out;
        out.texCoord = texCoord;
        if (const auto found = extensions.find("KHR_texture_transform");
            found != extensions.end()) {
            const std::string ext = at + "/extensions/KHR_texture_transform";
            const tinygltf::Value& t = found->second;
            if (!t.IsObject())
                context_.fail(ext, "expected an object");
            if (t.Has("offset"))
                out.transform.offset = vec2(t.Get("offset"), ext + "/offset");
            if (t.Has("rotation"))
                out.transform.rotation = number(t.Get("rotation"), ext + "/rotation");
            if (t.Has("scale"))
                out.transform.scale = vec2(t.Get("scale"), ext + "/scale");
            if (t.Has("texCoord")) {
                if (!t.Get("texCoord").IsInt() || t.Get("texCoord").Get<int>() < 0)
                    context_.fail(ext + "/texCoord", "expected a texture coordinate set number");
                out.texCoord = t.Get("texCoord").Get<int>();
            }
        }
        if (out.texCoord > 1)
            return TextureSlot{};  // warned about by the validator
        out.texture = texture(std::size_t(index));
        return out;
    }

    std::shared_ptr<const Texture> texture(std::size_t i) {
        if (auto found = textures_.find(i); found != textures_.end())
            return found->second;
        const tinygltf::Texture& source = model_.textures[i];
        std::shared_ptr<const Texture> made;
        if (source.source >= 0) {
            auto texture = std::make_shared<Texture>();
            texture->name = source.name;
            const std::size_t image = std::size_t(source.source);
            if (!images_.count(image)) {
                // Collecting, an image that fails is null, so that it is reported once.
                images_[image] = nullptr;
                context_.check([&] { images_[image] = decodeImage(parsed_, image, context_); });
            }
            texture->image = images_[image];
            if (source.sampler >= 0) {
                const tinygltf::Sampler& s = model_.samplers[std::size_t(source.sampler)];
                texture->sampler.magFilter = filter(s.magFilter, TextureFilter::Linear);
                texture->sampler.minFilter = filter(s.minFilter, TextureFilter::LinearMipmapLinear);
                texture->sampler.wrapS = wrap(s.wrapS);
                texture->sampler.wrapT = wrap(s.wrapT);
            }
            made = std::move(texture);
        }
        textures_[i] = made;
        return made;
    }

    const ParsedGltf& parsed_;
    const tinygltf::Model& model_;
    const Context& context_;
    std::map<std::size_t, std::shared_ptr<const Image>> images_;
    std::map<std::size_t, std::shared_ptr<const Texture>> textures_;
};

}  // namespace

std::vector<std::shared_ptr<const Material>> prepareMaterials(const ParsedGltf& parsed,
                                                              const Context& context) {
    MaterialBuilder builder(parsed, context);
    std::vector<std::shared_ptr<const Material>> materials;
    for (std::size_t i = 0; i < parsed.model.materials.size(); ++i) {
        std::shared_ptr<const Material> material;  // collecting, null when it fails
        context.check([&] { material = builder.material(i); });
        materials.push_back(std::move(material));
    }
    return materials;
}

}  // namespace sg::gltf
