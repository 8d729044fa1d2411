#pragma once
// Images given by the user (`seahold track` frames, seabed texture pictures) are checked before
// any decoder sees them: the file must be a regular file of at most kMaxImageBytes, of a format
// whose header seahold reads itself (PNG, JPEG, BMP, PGM/PPM/PBM), and the dimensions in that
// header must stay within a pixel budget, so a file that claims 100000 x 100000 pixels is
// refused without allocating anything.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace seahold::io {

inline constexpr std::uint64_t kDefaultMaxImagePixels = 64'000'000;  ///< 64 Mpixel
inline constexpr std::uintmax_t kMaxImageBytes = 1u << 30;           ///< 1 GiB

struct ImageHeader {
  std::string format;  ///< "png", "jpeg", "bmp", "pnm"
  std::uint64_t width = 0, height = 0;
};

/// The dimensions in a header (the first bytes of the file, up to 64 KiB suffice for PNG, BMP
/// and PNM; JPEG markers are walked up to the first SOFn). nullopt-like: throws InputError
/// naming `file` and `key` for an unknown format or a malformed header.
ImageHeader parseImageHeader(std::string_view bytes, const std::string& file, const std::string& key);

/// Checks the file (regular, readable, not a link loop, at most kMaxImageBytes) and its
/// header's dimensions (both >= 1, width x height <= max_pixels). Throws InputError.
ImageHeader checkImageFile(const std::filesystem::path& file, const std::string& key,
                           std::uint64_t max_pixels = kDefaultMaxImagePixels);

}  // namespace seahold::io
