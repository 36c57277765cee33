// Inputs that fuzz_image found, each a bug in stb_image v2.27 (Debian's libstb) fixed in the
// patched copy third_party/stb/stb_image.h (FACET PATCH n). Each case has the fuzzer's input
// as found and a minimal hand-written one.
//
// How each fails without its fix: patch 1 is an array overrun inside the decoder's struct
// (UBSan's bounds check in scripts/test-sanitize.sh reports it; every build checks the
// refusal reason), patch 2 never returns (the test times out), patch 3 reads past a heap buffer
// (ASan) and returns wrong pixels (checked here in every build), patch 4 returns uninitialized
// memory as pixels (checked: the file is refused), patch 5 dereferences null (SEGV), patch 6
// allocates what a chunk claims before reading it (checked by the refusal reason), patches 7 and
// 8 are undefined behaviour (UBSan), patch 9 gives wrong pixels (checked in every build), patch
// 10, 11 and 12 are undefined behaviour (UBSan).
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "tests/stability/stability_support.h"
#include "third_party/stb/stb_image.h"

using namespace facet;

namespace {

std::vector<std::uint8_t> bytes(const char* s, std::size_t n) {
    return {reinterpret_cast<const std::uint8_t*>(s), reinterpret_cast<const std::uint8_t*>(s) + n};
}
#define FACET_BYTES(lit) bytes(lit, sizeof(lit) - 1)

// The fuzzer's inputs start with its mode byte (desired channels, float); these are the rest.
std::span<const std::uint8_t> file_part(const std::vector<std::uint8_t>& input) {
    return std::span<const std::uint8_t>(input).subspan(1);
}

std::string stb_reason_of_jpeg_load(std::span<const std::uint8_t> file) {
    int w = 0, h = 0, c = 0;
    stbi_uc* px = stbi_load_from_memory(file.data(), int(file.size()), &w, &h, &c, 0);
    if (px) {
        stbi_image_free(px);
        return "decoded";
    }
    const char* why = stbi_failure_reason();
    return why ? why : "";
}

}  // namespace

TEST_CASE("fuzz regression (patch 1): a JPEG huffman table with more than 256 codes is refused") {
    // Found: a valid baseline JPEG with one DHT count byte changed to 0xfe (sum 0x10c codes).
    const auto found = FACET_BYTES(
        "\x00\xff\xd8\xff\xdb\x00\x43\x00\x10\x0b\x0c\x0e\x0c\x0a\x10\x0e\x0d\x0e\x12\x11\x10\x13"
        "\x18\x28\x1a\x18\x16\x16\x18\x31\x23\x25\x1d\x28\x3a\x33\x3d\x3c\x39\x33\x38\x37\x40\x48"
        "\x5c\x4e\x40\x44\x57\x45\x37\x38\x50\x6d\x51\x57\x5f\x62\x67\x68\x67\x3e\x4d\x71\x79\x70"
        "\x64\x78\x5c\x65\x67\x63\xff\xc4\x00\x1f\x00\x00\x01\x05\x01\x01\x01\x01\x01\x01\x00\x00"
        "\x00\x00\x00\xfe\x00\x00\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\xff\xc4\x00\xb5\x10"
        "\x00\x02\x01\x03\x03\x02\x04\x03\x05\x05\x04\x04\x00\x00\x01\x7d\x01\x02\x03\x00\x04\x11"
        "\x05\x12\x21\x31\x41\x06\x13\x51\x61\x07\x22\x71\x14\x32\x81\x91\xa1\x08\x23\x42\xb1\xc1"
        "\x15\x52\xd1\xf0\x24\x33\x62\x72\x82\x09\x0a\x16\x17\x18\x19\x1a\x25\x26\x27\x28\x29\x2a"
        "\x34\x35\x36\x37\x38\x39\x3a\xff\xda\x00\x08\x01\x01\x00\x01\x05\x00\x8b\xc3\x37\x10\xd4"
        "\x5a\x85\xbe\x96\x62\xb2\xd7\x3c\xc8\x66\xb0\xb6\x5f\xff\xda\x00\x08\x01\x01\x00\x06\x3f"
        "\x00\x26\x17\x86\x30\x78\xcc\xe4\x85\xcf\xb7\x1d\x7f\x1f\x5a\x16\xd7\x51\xcd\x25\xd4\x5c"
        "\xb4\x90\xa8\x30\x90\x4e\x47\x27\x07\x18\xeb\xc0\xef\x44\x24\xd7\x37\x64\x0c\x88\xde\xe0"
        "\x8f\xc7\x24\xfb\xd4\x70\xea\xae\xab\x7a\xa7\x12\x42\xf1\x97\xcf\x3c\x0d\xc0\x15\xe4\x11"
        "\xd3\x3d\x6b\xff\xd9");
    // Minimal: SOI, then a DHT whose 16 counts sum to 510.
    const auto minimal = FACET_BYTES(
        "\xff\xd8\xff\xc4\x00\x13\x00\xff\xff\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00");
    for (const auto file : {file_part(found), std::span<const std::uint8_t>(minimal)}) {
        CHECK_THROWS_WITH_AS(decode_image(file, "t.jpg"),
                             "t.jpg: not an image (unknown image type)", ImageError);
        // The JPEG loader itself names the reason (the unpatched one overruns and says nothing).
        CHECK(stb_reason_of_jpeg_load(file) == "bad DHT header");
    }
}

TEST_CASE("fuzz regression (patch 2): a truncated RLE .hdr is refused instead of looping forever") {
    // Found: an RLE scanline header, then the file ends inside the runs (3 rows of 10 announced).
    const auto found = FACET_BYTES(
        "\x00\x23\x3f\x52\x41\x44\x49\x41\x4e\x43\x45\x0a\x46\x4f\x52\x4d\x41\x54\x3d\x33\x32\x2d"
        "\x62\x69\x74\x5f\x72\x6c\x65\x5f\x72\x67\x62\x65\x0a\x0a\x2d\x59\x20\x33\x20\x2b\x58\x20"
        "\x31\x30\x0a\x02\x02\x00\x0a\x85\x64\x05\x00\x09\x12\x1b\x24\x85\x78\x05\x01\x0a\x13\x50"
        "\x36\x0a\x8c\x02\x0b\x14\x1d\x26\x8a\x82");
    const auto truncated =
        FACET_BYTES("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n\x02\x02\x00\x08");
    // A zero-length dump in the middle of a complete file makes no progress either.
    const auto zero_dump = FACET_BYTES(
        "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n\x02\x02\x00\x08\x00\x88\x01\x88\x02"
        "\x88\x03\x88\x80");
    for (const auto file : {file_part(found), std::span<const std::uint8_t>(truncated),
                            std::span<const std::uint8_t>(zero_dump)}) {
        CHECK_THROWS_WITH_AS(decode_image(file, "t.hdr"), "t.hdr: corrupt image (corrupt)",
                             ImageError);
    }
    // The same file, complete, decodes: the fix refuses only what makes no progress.
    const auto complete = FACET_BYTES(
        "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n\x02\x02\x00\x08\x88\x80\x88\x40\x88\x20"
        "\x88\x81");
    const Image img = decode_image(complete, "ok.hdr");
    REQUIRE(img.is_float);
    REQUIRE(img.width == 8);
    // RGBE of powers of two decodes exactly (was the default Approx).
    CHECK(img.f32[0] == 1.0f);  // 128 * 2^(129-136)
    CHECK(img.f32[1] == 0.5f);
    CHECK(img.f32[2] == 0.25f);
}

TEST_CASE("fuzz regression (patches 3, 4, 9): 16-bit PNM channel conversion and byte order, "
          "truncated PNM") {
    // Found: a P6 with maxval 2552 (16-bit samples), 4 channels requested, and fewer bytes than
    // the 4x2 pixels need. Unpatched: a heap overrun in the 16->8 step (3), and pixels read
    // from uninitialized memory (4). Now refused as truncated.
    const auto found = FACET_BYTES(
        "\x04\x50\x36\x0a\x23\x20\x66\x61\x63\x65\x74\x20\x73\x65\x65\x64\x0a\x34\x20\x32\x0a\x32"
        "\x35\x35\x32\x0a\x32\x35\x35\x0a\x00\x25\x4a\x6f\x94\xb9\xde\x03\x0a\x00\x25\x4a\x6f\x94"
        "\xb9\xde\x03\x28\x4d\x72\x97");
    for (int channels : {0, 3, 4})
        CHECK_THROWS_WITH_AS(decode_image(file_part(found), "t.ppm", channels),
                             "t.ppm: corrupt image (bad PNM)", ImageError);
    const auto truncated8 = FACET_BYTES("P5\n4 4\n255\n\x01\x02\x03");
    CHECK_THROWS_WITH_AS(decode_image(truncated8, "t.pgm"), "t.pgm: corrupt image (bad PNM)",
                         ImageError);

    // Complete 16-bit files convert correctly: a 2x1 grayscale PGM; 16->8 keeps the high byte,
    // which PNM stores first (patch 9: it was read in host order, giving 0x34 and 0xcd).
    const auto pgm = FACET_BYTES("P5\n2 1\n65535\n\x12\x34\xab\xcd");
    const Image gray = decode_image(pgm, "g.pgm");
    REQUIRE(gray.channels == 1);
    CHECK(gray.u8 == std::vector<std::uint8_t>{0x12, 0xab});
    const Image as_rgb = decode_image(pgm, "g.pgm", 3);
    REQUIRE(as_rgb.channels == 3);
    CHECK(as_rgb.u8 == std::vector<std::uint8_t>{0x12, 0x12, 0x12, 0xab, 0xab, 0xab});
    const Image as_rgba = decode_image(pgm, "g.pgm", 4);
    REQUIRE(as_rgba.channels == 4);
    CHECK(as_rgba.u8 == std::vector<std::uint8_t>{0x12, 0x12, 0x12, 0xff, 0xab, 0xab, 0xab, 0xff});
    // And a 16-bit RGB one to 4 channels (the found input's path, complete).
    const auto ppm = FACET_BYTES("P6\n1 1\n65535\n\x10\x00\x80\x00\xff\x00");
    const Image rgba = decode_image(ppm, "c.ppm", 4);
    REQUIRE(rgba.channels == 4);
    CHECK(rgba.u8 == std::vector<std::uint8_t>{0x10, 0x80, 0xff, 0xff});
}

TEST_CASE(
    "fuzz regression (patch 5): a PIC whose packets fail to decode is refused, not converted") {
    // Found: the pic seed with its packet data cut short, decoded with 1 channel requested.
    // Unpatched: the failed decode's null buffer went on to the channel conversion (SEGV).
    const auto found = FACET_BYTES(
        "\x7e\x53\x80\xf6\x34\x66\x61\x63\x65\x74\x20\x73\x65\x65\x64\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x50\x49\x43\x54\x00\x02\x00\x02\x3f\x80\x00\x00\x00\x03\x00\x00\x01\x08\x00\xe0\x00"
        "\x08\x02\x10\x00\x00\x63\x28\x50\x4c\x54\x45\x00\x28\x63\x28\x28\x63\x81\xff");
    for (int channels : {1, 2, 3})
        CHECK_THROWS_WITH_AS(decode_image(file_part(found), "t.pic", channels),
                             "t.pic: corrupt image (bad file)", ImageError);
    // Minimal: a 1x1 PIC header with one uncompressed RGB packet and one byte of its 3.
    std::string minimal("\x53\x80\xf6\x34", 4);
    minimal += std::string(84, '\0') + "PICT";
    minimal +=
        std::string("\x00\x01\x00\x01\x3f\x80\x00\x00\x00\x03\x00\x00\x00\x08\x00\xe0\x10", 17);
    const auto file = bytes(minimal.data(), minimal.size());
    CHECK_THROWS_WITH_AS(decode_image(file, "m.pic", 3), "m.pic: corrupt image (bad file)",
                         ImageError);
}

TEST_CASE(
    "fuzz regression (patch 6): a PNG chunk longer than the file is refused before allocating") {
    // Found: the RGBA seed with its IDAT length changed to 644808787 bytes (the file has 141).
    // Unpatched: the decoder grew its buffer to 644 MB, then noticed the data was missing.
    const auto found = FACET_BYTES(
        "\x04\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x05\x00"
        "\x00\x00\x05\x08\x06\x00\x00\x00\x8d\xe5\x00\x00\x26\x6f\x00\x53\x49\x44\x41\x54\x78\xda"
        "\x4d\xca\xab\x11\x80\x30\x14\x05\xd1\x7d\xc0\x4c\x14\xe8\x24\x0e\x15\x14\x22\x93\x42\x28"
        "\x22\x45\x50\x0e\xe5\xf0\x2b\x8a\x0b\x0a\x71\xcc\xce\x02\xec\x13\x1c\x0b\x9c\x2b\x5c\x1b"
        "\xdc\xe6\xf2\x1b\x7b\xfb\x6b\x14\x71\xb9\x97\x28\x49\x0a\xed\x50\xa9\xbe\x44\xf3\x61\x94"
        "\x24\xb3\x75\xdf\x89\x4e\x74\xa2\x93\xc2\x03\x32\xdd\x0c\x0a\x10\x96\x65\xda\x00\x00\x00"
        "\x00\x49\x45\x4e\x44\xae\x42\x60\x82");
    CHECK_THROWS_WITH_AS(decode_image(file_part(found), "t.png", 4),
                         "t.png: corrupt image (IDAT past end)", ImageError);
    // Minimal: a 1x1 PNG whose IDAT claims about 1 GiB, then more than the 2^30 limit.
    auto png = test::png_gray(1, 1);
    const std::size_t idat = 8 + 25;  // signature, IHDR chunk
    REQUIRE(std::memcmp(png.data() + idat + 4, "IDAT", 4) == 0);
    png[idat] = 0x3f;  // length 0x3f0000xx: under the 2^30 limit, far past the end
    CHECK_THROWS_WITH_AS(decode_image(png, "m.png"), "m.png: corrupt image (IDAT past end)",
                         ImageError);
    png[idat] = 0x7f;  // over 2^30: refused whatever the source
    CHECK_THROWS_WITH_AS(decode_image(png, "m.png"), "m.png: corrupt image (IDAT size limit)",
                         ImageError);
}

TEST_CASE("fuzz regression (patch 7): numbers that overflow int in a PNM header are refused") {
    // Found: a P5 whose maxval is 52655265523. Unpatched: signed overflow (UBSan reports it in
    // scripts/test-sanitize.sh), then whatever the wrapped value meant.
    const auto found = FACET_BYTES(
        "\x00\x50\x35\x0a\x23\x20\x66\x61\x63\x65\x31\x0a\x36\x35\x0a\x35\x0a\x35\x32\x36\x35\x35"
        "\x32\x36\x35\x35\x32\x33\x3d\x0a\x00\x00\x3a");
    CHECK_THROWS_WITH_AS(decode_image(file_part(found), "t.pgm"),
                         "t.pgm: not an image (unknown image type)", ImageError);
    // Width, height and maxval just past int, and the largest valid maxval for contrast. (The
    // parse stops at the digit that overflows, reads as 0, and the rest is the next number.)
    CHECK_THROWS_WITH_AS(decode_image(FACET_BYTES("P5\n2147483648 1\n255\n\x01"), "w.pgm"),
                         "w.pgm: invalid image size 0x8", ImageError);
    CHECK_THROWS_WITH_AS(decode_image(FACET_BYTES("P5\n1 2147483648\n255\n\x01"), "h.pgm"),
                         "h.pgm: invalid image size 1x0", ImageError);
    CHECK_THROWS_WITH_AS(decode_image(FACET_BYTES("P5\n1 1\n2147483648\n\x01"), "m.pgm"),
                         "m.pgm: not an image (unknown image type)", ImageError);
    CHECK_THROWS_WITH_AS(decode_image(FACET_BYTES("P5\n1 1\n0\n\x01"), "z.pgm"),
                         "z.pgm: not an image (unknown image type)", ImageError);
    const Image ok = decode_image(FACET_BYTES("P5\n1 1\n65535\n\xff\x00"), "ok.pgm");
    CHECK(ok.u8 == std::vector<std::uint8_t>{0xff});
}

TEST_CASE("fuzz regression (patch 8): JPEG entropy data that runs the bit reader dry") {
    // Found: the 4:2:0 seed with bytes changed in its tables and scan. Unpatched, the bit reader
    // went on past the bits it had (code_bits < 0, then a shift by 34: UBSan reports it in
    // scripts/test-sanitize.sh) before the decoder gave up at a later marker.
    const auto found = FACET_BYTES(
        "\x00\xff\xd8\xff\xdb\x00\x43\x00\x10\x0b\x0c\x0e\x0c\x13\x10\x0e\x0d\x0e\x12\x11\x10\x13"
        "\x18\x28\x1a\x18\x16\x16\x18\x31\x23\x25\x1d\x28\x3a\x33\x3d\x3c\x39\x33\x38\x37\x40\x48"
        "\xa7\xb1\xbf\xbb\x57\x45\x37\x38\x50\x6d\x51\x57\x5f\x62\x67\x68\x67\x3e\x4d\x71\x79\x70"
        "\x6b\x78\x5c\x65\x67\x63\xff\xc4\x00\x1f\x00\x00\x01\x05\x01\x01\x01\x01\x01\x01\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\xff\xc4\x00\xb5\x10"
        "\x00\x02\x01\x03\x03\x02\x04\x03\x05\x05\x04\x04\x00\x00\x01\x7d\x01\x02\x03\x00\x04\x11"
        "\x05\x12\x21\x31\x41\x06\x13\x51\x61\x07\x22\x71\x14\x32\x81\x91\xa1\x08\x23\x42\x38\x50"
        "\x6d\x51\x57\x5f\x62\x67\x68\x67\x3e\x4d\x71\x79\x70\x6b\x78\x5c\x65\x67\x63\xff\xc4\x00"
        "\x1f\x00\x00\x01\x05\x01\x01\x01\x01\x01\x01\x00\x00\x00\x00\x00\x00\x00\x00\x01\x02\x03"
        "\x04\x05\x06\x07\x08\xb1\xc1\x15\x52\xd1\xf0\x24\x33\x62\x72\x82\x09\x0a\x16\x17\x18\x19"
        "\x1a\x25\x26\x27\x28\x29\x2a\x34\x35\x36\x37\x3c\x39\x3a\x43\x44\x45\x46\x47\x48\x49\x4a"
        "\x53\x54\x55\x56\x57\x58\x59\x5a\x63\x64\x65\x66\x67\x68\x69\x6a\x73\x74\x75\x76\x77\x78"
        "\x79\x7a\x83\x84\x8d\x86\x87\x88\x89\x8a\x92\x93\x94\x95\x96\x97\x98\x3d\x99\x9a\xa2\xa3"
        "\xa4\xa5\xa6\xa7\xa8\xa9\xaa\xb2\xb3\xb4\xb5\xb6\xb7\xb8\xb9\xba\xc2\xc3\xc4\xc5\xc6\xc7"
        "\xc8\xc9\xca\xd2\xd3\xd4\xd5\xd6\xd7\xd8\xd9\xda\xe1\xe2\xe3\xe4\xe5\xe6\xe7\xe8\xe9\xea"
        "\xf1\xf2\xf3\xf4\xf5\xf6\xf7\xf8\xf9\xfa\xff\xc0\x00\x11\x08\x00\x10\x00\x10\x03\x01\x22"
        "\x00\x02\x11\x00\x03\x11\x00\xff\xda\x00\x0c\x03\x01\x00\x02\x00\x03\x00\x00\x3f\x00\xe6"
        "\xed\x9c\xfe\x56\xb4\xb6\xbd\x9f\xd3\x8a\xd2\xb6\xd3\xfa\x6d\x5a\xf6\xda\x7f\x4e\x2a\xe4"
        "\x1f\xf1\xee\xff\xdb\xff\x00\xee\x9f\xe5\xe5\xfe\xd7\xef\x5f\xff\xd9");
    for (int channels : {0, 3})
        CHECK_THROWS_WITH_AS(decode_image(file_part(found), "t.jpg", channels),
                             "t.jpg: corrupt image (bad DQT type)", ImageError);
}

TEST_CASE("fuzz regression (patch 10): a PNG's zero-length first IDAT reads nothing") {
    // Found: the RGBA seed with its first IDAT's length set to 0 (and the chunk after it
    // garbled). Unpatched, stbi__getn memcpy'd 0 bytes into the not yet allocated (null) IDAT
    // buffer: undefined behaviour that UBSan reports (scripts/test-sanitize.sh).
    const auto found = FACET_BYTES(
        "\x04\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x05\x00"
        "\x00\x00\x05\x08\x06\x00\x00\x00\x11\x00\x00\x00\x00\x00\x00\x00\x49\x44\x41\x54\x78\xda"
        "\x4d\xca\xab\x11\x80\x30\x14\x05\xd1\x7d\xc0\x4c\x14\xe8\x24\x0e\x15\x14\x22\x93\x42\x22"
        "\xbf\x0e\x50\xe5\x28\xf0\x2b\x8a\x0b\x0a\x71\xcc\xce\x02\xec\x13\x1c\x0b\x9c\x2b\x5c\x1b"
        "\xdc\xe6\xf2\x1b\x7b\xfb\x6b\x14\x71\xb9\x97\x28\x49\x0a\xed\x50\xa9\xbe\x44\xf3\x61\x94"
        "\x24\xb3\x75\xdf\x89\x4e\x74\xa2\x93\xc2\x03\x34\xdd\x26\x0a\x10\x96\x65\xda\x00\x00\x00"
        "\x00\x49\x45\x4e\x44\xae\x42\x7a\x82");
    try {
        (void)decode_image(file_part(found), "t.png", 4);
        FAIL("the garbled PNG was decoded");
    } catch (const ImageError& e) {
        const std::string what = e.what();
        CHECK(what.rfind("t.png: ", 0) == 0);
        CHECK_MESSAGE(what.find("PNG chunk not known") != std::string::npos, what);
    }
    // Minimal: a valid 1x1 gray PNG with an empty IDAT before the real one still decodes.
    auto png = test::png_gray(1, 1, 200);
    const std::size_t idat = 8 + 25;  // signature, IHDR chunk
    REQUIRE(std::memcmp(png.data() + idat + 4, "IDAT", 4) == 0);
    const std::uint8_t empty_idat[12] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xaf, 0x06, 0x1e};
    png.insert(png.begin() + std::ptrdiff_t(idat), std::begin(empty_idat), std::end(empty_idat));
    const Image img = decode_image(png, "e.png");
    CHECK(img.width == 1);
    CHECK(img.height == 1);
    REQUIRE(img.u8.size() == std::size_t(img.channels));
    CHECK(int(img.u8[0]) == 200);
}

TEST_CASE("fuzz regression (patch 11): a PSD's white-matte removal stays in range") {
    // Found: a 3x2 RGBA PSD (after the mode byte) whose colours are darker than their alpha
    // allows. Unpatched, un-matting gave -715.5, converted to unsigned char: undefined behaviour
    // that UBSan reports (scripts/test-sanitize.sh).
    const auto found = FACET_BYTES(
        "\x04\x38\x42\x50\x53\x00\x01\x00\x00\x00\x00\x00\x03\x00\x08\x00\x00\x00\x02\x00\x00\x00"
        "\x03\x00\x08\x00\x03\x00\x00\x00\x00\x00\x00\x00\x23\x3f\x52\x41\x44\x49\x41\x4e\x43\x45"
        "\x0a\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\xf9"
        "\xff\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x43\x67\x42\x49\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x4b\x00\x04\x02\xb4\x18");
    const Image found_img = decode_image(file_part(found), "t.psd", 4);
    CHECK(found_img.width == 3);
    CHECK(found_img.height == 2);
    // Minimal: a 1x1 RGBA PSD (raw, planar) with R = 0, G = 255, B = 200, A = 128. Un-matting is
    // c / a + 255 (1 - 1 / a), a = 128/255: R gives -253 (clamped to 0), B 145.4 (145).
    const auto psd = FACET_BYTES(
        "8BPS\x00\x01\x00\x00\x00\x00\x00\x00\x00\x04\x00\x00\x00\x01\x00\x00\x00\x01\x00\x08"
        "\x00\x03\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\xff\xc8\x80");
    const Image img = decode_image(psd, "m.psd", 4);
    REQUIRE(img.u8.size() == 4);
    CHECK(int(img.u8[0]) == 0);
    CHECK(int(img.u8[2]) == 145);
    CHECK(int(img.u8[3]) == 128);
}

TEST_CASE("fuzz regression (patch 12): a JPEG code from a Huffman table the stream never defined") {
    // Found: a progressive JPEG (after the mode byte) whose AC scan uses a table no DHT defined.
    // The decoder's tables are not zeroed, so the code size read there was 32, and the 32-bit
    // code buffer was shifted by it: undefined behaviour that UBSan reports
    // (scripts/test-sanitize.sh; x86 shifts by 0 instead and decodes on with garbage). Now the
    // code is refused.
    const auto found = FACET_BYTES(
        "\x00\xff\xd8\xff\xdb\x00\x43\x00\x10\x0b\x0c\xc6\xc7\xc9\x3e\x35\x00\x00\x00\x0a\x3f\x52"
        "\x41\x44\x49\x41\x4e\x43\x45\x00\xcf\x4f\x52\x4d\x41\x54\x3d\x33\x32\x2d\x62\x69\x74\x5f"
        "\x72\x6c\x65\x5f\x72\x67\x62\x65\x0a\x45\x58\x50\x4f\x53\x55\x52\x45\x3d\x30\x2e\x30\x0a"
        "\x0a\x2d\x59\x20\x32\x20\x2b\x58\x20\x32\x35\x35\x0a\x20\x81\x81\x00\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x61\x01\x2d\x2c\x2b\x2a\x29\x28\xd8\xd9"
        "\xda\xe1\xe2\xe3\x64\x6b\x6a\x69\x68\x26\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02"
        "\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x2b"
        "\x58\x20\x02\x02\x02\x02\x41\x64\x6f\x62\x65\x02\x66\x65\xa2\xa3\x21\xf9\x04\xa4\xa5\xa6"
        "\xa7\xa8\xa9\xaa\xff\xc2\x00\x0b\x08\x08\x10\x00\x10\x01\x01\x11\x00\xff\xda\x00\x08\x01"
        "\x01\x00\x16\x20\x21\xf9\x04\x35\x35");
    // The refused code ends the scan early; the decoder then finds data where the next marker
    // should be.
    CHECK_THROWS_WITH_AS(decode_image(file_part(found), "t.jpg", int(found[0]) % 5),
                         "t.jpg: corrupt image (expected marker)", ImageError);
}
