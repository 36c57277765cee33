#pragma once
// CPU images: 8-bit or float, 1-4 channels, rows top to bottom. Loading (stb_image, .hdr as
// float) and saving (PNG via stb_image_write, EXR via tinyexr).
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace facet {

struct ImageError : std::runtime_error {
    using std::runtime_error::runtime_error;  // "textures/albedo.png: not an image (...)"
};

struct Image {
    int width = 0, height = 0, channels = 0;
    bool is_float = false;
    std::vector<std::uint8_t> u8;  // when !is_float: width*height*channels
    std::vector<float> f32;        // when is_float
    std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
    bool empty() const { return width == 0 || height == 0; }
};

// Largest texture edge accepted from files (bigger inputs are refused, not tried).
inline constexpr int kMaxImageEdge = 16384;

// Decodes PNG/JPEG/TGA/BMP/PSD/GIF/HDR/PIC/PNM. `.hdr` (Radiance) decodes to float.
// Throws ImageError naming `name` (a path or "material 'x' embedded image").
Image load_image(const std::filesystem::path& path, int desired_channels = 0);
Image decode_image(std::span<const std::uint8_t> bytes, const std::string& name,
                   int desired_channels = 0, bool force_float = false);

// PNG from 8-bit data (or float data clamped to [0,1] and quantized). Throws ImageError.
void save_png(const std::filesystem::path& path, const Image& image);
// 16-bit PNG (grayscale previews of depth).
void save_png16(const std::filesystem::path& path, int width, int height,
                std::span<const std::uint16_t> gray);
// EXR (float, 1-4 channels, half not used: values survive exactly). Throws ImageError.
void save_exr(const std::filesystem::path& path, const Image& image);
Image load_exr(const std::filesystem::path& path);

// Flip rows in place (GL readback is bottom-up).
void flip_vertical(Image& image);

}  // namespace facet
