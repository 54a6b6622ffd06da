// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/Image.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#ifdef RESY_HAS_PNG
#include <png.h>

#include <csetjmp>
#endif

namespace ReSy {

#ifdef RESY_HAS_PNG

namespace {

// libpng reports errors by longjmp; these functions hold no C++ objects with destructors
// between setjmp and the libpng calls, so the jump is safe.
bool write_png_rows(std::FILE* file, const Image& image, png_bytep* rows, bool opaque)
{
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if(png == nullptr)
    return false;
  png_infop info = png_create_info_struct(png);
  if(info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  if(opaque)
    png_set_filler(png, 0, PNG_FILLER_AFTER); // the rows stay RGBA in memory; libpng drops the alpha byte
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool read_png_file(std::FILE* file, int& width, int& height, std::vector<std::uint8_t>& pixels,
                   std::vector<png_bytep>& rows)
{
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if(png == nullptr)
    return false;
  png_infop info = png_create_info_struct(png);
  if(info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int color_type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  // Bound the size before allocating: a hostile header must not request gigabytes.
  if(w == 0 || h == 0 || w > 65536 || h > 65536 || static_cast<std::uint64_t>(w) * h > (1ull << 28)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if(depth == 16)
    png_set_strip_16(png);
  if(color_type == PNG_COLOR_TYPE_PALETTE)
    png_set_palette_to_rgb(png);
  if(color_type == PNG_COLOR_TYPE_GRAY && depth < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if(png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_tRNS_to_alpha(png);
  if(color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(png);
  if(!(color_type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  if(png_get_rowbytes(png, info) != 4 * static_cast<std::size_t>(w)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  pixels.resize(4 * static_cast<std::size_t>(w) * h);
  rows.resize(h);
  for(png_uint_32 y = 0; y < h; ++y)
    rows[y] = pixels.data() + 4 * static_cast<std::size_t>(w) * y;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

} // namespace

Error_code write_png(const std::string& path, const Image& image)
{
  if(image.empty() || image.pixels.size() != 4 * static_cast<std::size_t>(image.width) * image.height)
    return Error_code::ERROR_INVALID_ARGUMENT;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for(int y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + 4 * static_cast<std::size_t>(image.width) * y);
  // An opaque picture is written as RGB: a quarter less data to compress.
  bool opaque = true;
  for(std::size_t i = 3; i < image.pixels.size() && opaque; i += 4)
    opaque = image.pixels[i] == 255;
  const bool written = write_png_rows(file, image, rows.data(), opaque);
  const bool closed = std::fclose(file) == 0;
  if(!written || !closed) {
    std::remove(path.c_str());
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return Error_code::OK;
}

Error_code read_png(const std::string& path, Image& image)
{
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_OPEN_FILE;
  unsigned char signature[8] = {};
  const bool is_png = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
  if(!is_png) {
    std::fclose(file);
    return Error_code::ERROR_MALFORMED_FILE;
  }
  std::rewind(file);
  Image result;
  std::vector<png_bytep> rows;
  const bool ok = read_png_file(file, result.width, result.height, result.pixels, rows);
  std::fclose(file);
  if(!ok)
    return Error_code::ERROR_MALFORMED_FILE;
  image = std::move(result);
  return Error_code::OK;
}

#else // no libpng linked: a minimal encoder (stored deflate blocks) that any PNG reader accepts

namespace {

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t n)
{
  static std::uint32_t table[256];
  static const bool filled = [] {
    for(std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for(int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      table[i] = c;
    }
    return true;
  }();
  (void)filled;
  for(std::size_t i = 0; i < n; ++i)
    crc = table[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
  return crc;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t x)
{
  for(int k = 3; k >= 0; --k)
    out.push_back(static_cast<std::uint8_t>(x >> (8 * k)));
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data)
{
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const std::uint32_t crc = crc32_update(0xffffffffu, out.data() + start, out.size() - start) ^ 0xffffffffu;
  put32(out, crc);
}

std::uint32_t get32(const std::uint8_t* p) { return (std::uint32_t(p[0]) << 24) | (p[1] << 16) | (p[2] << 8) | p[3]; }

} // namespace

Error_code write_png(const std::string& path, const Image& image)
{
  if(image.empty() || image.pixels.size() != 4 * static_cast<std::size_t>(image.width) * image.height)
    return Error_code::ERROR_INVALID_ARGUMENT;
  // Scanlines with filter byte 0, wrapped in a zlib stream of stored blocks (at most 65535 bytes each).
  const std::size_t stride = 4 * static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> raw;
  raw.reserve((stride + 1) * image.height);
  for(int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), image.pixels.begin() + y * stride, image.pixels.begin() + (y + 1) * stride);
  }
  std::vector<std::uint8_t> z{0x78, 0x01};
  std::uint32_t a = 1, b = 0;
  for(const std::uint8_t byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  for(std::size_t at = 0; at < raw.size(); at += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    z.push_back(at + n >= raw.size() ? 1 : 0);
    z.push_back(static_cast<std::uint8_t>(n & 0xff));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n & 0xff));
    z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + at, raw.begin() + at + n);
  }
  put32(z, (b << 16) | a);
  std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put32(header, static_cast<std::uint32_t>(image.width));
  put32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 6, 0, 0, 0}); // 8-bit RGBA, deflate, adaptive filters, no interlace
  put_chunk(out, "IHDR", header);
  put_chunk(out, "IDAT", z);
  put_chunk(out, "IEND", {});
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  const bool written = std::fwrite(out.data(), 1, out.size(), file) == out.size();
  const bool closed = std::fclose(file) == 0;
  if(!written || !closed) {
    std::remove(path.c_str());
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return Error_code::OK;
}

Error_code read_png(const std::string& path, Image& image)
{
  // Reads what the encoder above writes (8-bit RGBA, stored blocks, filter 0); other PNGs need libpng.
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_OPEN_FILE;
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[65536];
  std::size_t n;
  while((n = std::fread(buffer, 1, sizeof buffer, file)) > 0 && bytes.size() < (std::size_t(1) << 31))
    bytes.insert(bytes.end(), buffer, buffer + n);
  std::fclose(file);
  static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if(bytes.size() < 8 || std::memcmp(bytes.data(), signature, 8) != 0)
    return Error_code::ERROR_MALFORMED_FILE;
  std::uint32_t w = 0, h = 0;
  std::vector<std::uint8_t> z;
  for(std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = get32(bytes.data() + at);
    if(length > bytes.size() - at - 12)
      return Error_code::ERROR_MALFORMED_FILE;
    const std::uint8_t* type = bytes.data() + at + 4;
    const std::uint8_t* data = type + 4;
    if(std::memcmp(type, "IHDR", 4) == 0) {
      if(length != 13 || data[8] != 8 || data[9] != 6 || data[12] != 0)
        return Error_code::ERROR_MALFORMED_FILE;
      w = get32(data);
      h = get32(data + 4);
    } else if(std::memcmp(type, "IDAT", 4) == 0)
      z.insert(z.end(), data, data + length);
    at += 12 + length;
  }
  if(w == 0 || h == 0 || w > 65536 || h > 65536 || static_cast<std::uint64_t>(w) * h > (1ull << 28) || z.size() < 2)
    return Error_code::ERROR_MALFORMED_FILE;
  std::vector<std::uint8_t> raw;
  std::size_t at = 2;
  while(true) {
    if(at + 5 > z.size() || (z[at] & 0x06) != 0)
      return Error_code::ERROR_MALFORMED_FILE; // only stored blocks
    const bool last = z[at] & 1;
    const std::size_t len = z[at + 1] | (z[at + 2] << 8);
    at += 5;
    if(at + len > z.size())
      return Error_code::ERROR_MALFORMED_FILE;
    raw.insert(raw.end(), z.begin() + at, z.begin() + at + len);
    at += len;
    if(last)
      break;
  }
  const std::size_t stride = 4 * static_cast<std::size_t>(w);
  if(raw.size() != (stride + 1) * h)
    return Error_code::ERROR_MALFORMED_FILE;
  Image result;
  result.width = static_cast<int>(w);
  result.height = static_cast<int>(h);
  result.pixels.resize(stride * h);
  for(std::size_t y = 0; y < h; ++y) {
    if(raw[y * (stride + 1)] != 0)
      return Error_code::ERROR_MALFORMED_FILE;
    std::memcpy(result.pixels.data() + y * stride, raw.data() + y * (stride + 1) + 1, stride);
  }
  image = std::move(result);
  return Error_code::OK;
}

#endif // RESY_HAS_PNG

} // namespace ReSy
