#include "seahold/io/image_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

#include "seahold/core/error.hpp"

namespace seahold::io {

namespace {

constexpr std::size_t kHeaderBytes = 1u << 16;

std::uint32_t be16(std::string_view b, std::size_t i) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i])) << 8) | static_cast<unsigned char>(b[i + 1]);
}
std::uint32_t be32(std::string_view b, std::size_t i) { return (be16(b, i) << 16) | be16(b, i + 2); }
std::uint32_t le32(std::string_view b, std::size_t i) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[i + static_cast<std::size_t>(k)]);
  return v;
}

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& what) {
  throw InputError(file, key, what, "a PNG, JPEG, BMP or PNM image with a well-formed header");
}

/// JPEG: walk the markers from SOI to the first start-of-frame (SOF0..SOF15 but DHT, JPG, DAC).
ImageHeader jpeg(std::string_view b, const std::string& file, const std::string& key) {
  std::size_t i = 2;
  while (i + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[i]) != 0xFF) bad(file, key, "a JPEG with a broken marker");
    const auto marker = static_cast<unsigned char>(b[i + 1]);
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
      i += 2;
      continue;
    }
    const std::uint32_t len = be16(b, i + 2);
    if (len < 2) bad(file, key, "a JPEG segment of length < 2");
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (i + 9 > b.size() || len < 7) bad(file, key, "a JPEG cut inside its frame header");
      return {"jpeg", be16(b, i + 7), be16(b, i + 5)};
    }
    if (marker == 0xD9 || marker == 0xDA) bad(file, key, "a JPEG without a frame header");
    i += 2 + len;
  }
  bad(file, key, "a JPEG without a frame header in its first 64 KiB");
}

/// PNM: "P1".."P6", then width and height as decimal numbers, '#' comments to end of line.
ImageHeader pnm(std::string_view b, const std::string& file, const std::string& key) {
  std::size_t i = 2;
  std::uint64_t dims[2] = {0, 0};
  for (auto& d : dims) {
    while (i < b.size() && (std::isspace(static_cast<unsigned char>(b[i])) || b[i] == '#')) {
      if (b[i] == '#')
        while (i < b.size() && b[i] != '\n') ++i;
      else
        ++i;
    }
    if (i >= b.size() || !std::isdigit(static_cast<unsigned char>(b[i]))) bad(file, key, "a PNM header without its size");
    int digits = 0;
    while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i]))) {
      if (++digits > 9) bad(file, key, "a PNM size of more than 9 digits");
      d = d * 10 + static_cast<std::uint64_t>(b[i++] - '0');
    }
  }
  return {"pnm", dims[0], dims[1]};
}

}  // namespace

ImageHeader parseImageHeader(std::string_view b, const std::string& file, const std::string& key) {
  if (b.size() >= 24 && b.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8)) {
    if (b.substr(12, 4) != "IHDR") bad(file, key, "a PNG whose first chunk is not IHDR");
    return {"png", be32(b, 16), be32(b, 20)};
  }
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8)
    return jpeg(b, file, key);
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
    const std::uint32_t info = le32(b, 14);
    if (info == 12) return {"bmp", le32(b, 18) & 0xFFFF, le32(b, 18) >> 16};  // OS/2 BITMAPCOREHEADER
    const auto w = static_cast<std::int32_t>(le32(b, 18));
    const auto h = static_cast<std::int32_t>(le32(b, 22));
    auto mag = [](std::int32_t v) { return v < 0 ? static_cast<std::uint64_t>(-static_cast<std::int64_t>(v)) : static_cast<std::uint64_t>(v); };
    return {"bmp", mag(w), mag(h)};
  }
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') return pnm(b, file, key);
  throw InputError(file, key, "an unrecognised image format", "a PNG, JPEG, BMP or PNM (PGM/PPM/PBM) image");
}

ImageHeader checkImageFile(const std::filesystem::path& path, const std::string& key, std::uint64_t max_pixels) {
  const std::string file = path.string();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ELOOP) throw InputError(file, key, "a symbolic link loop", "an image file");
    throw InputError(file, key, std::strerror(err), "an existing image file");
  }
  if (!S_ISREG(st.st_mode)) throw InputError(file, key, "not a regular file", "an image file");
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxImageBytes)
    throw InputError(file, key, std::to_string(st.st_size >> 20) + " MiB", "an image file of at most 1 GiB");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw InputError(file, key, std::strerror(errno), "a readable image file");
  std::string head(kHeaderBytes, '\0');
  std::size_t got = 0;
  while (got < head.size()) {
    const ssize_t n = ::read(fd, head.data() + got, head.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  head.resize(got);
  if (got == 0) throw InputError(file, key, "a zero-length file", "an image file");
  const ImageHeader h = parseImageHeader(head, file, key);
  const std::string dims = std::to_string(h.width) + " x " + std::to_string(h.height) + " px";
  if (h.width == 0 || h.height == 0) throw InputError(file, key, dims, "an image at least 1 px a side");
  // Both factors are below 2^32, so the product cannot overflow 64 bits.
  if (h.width * h.height > max_pixels)
    throw InputError(file, key, dims,
                     "an image of at most " + std::to_string(max_pixels) +
                         " pixels (the limit: track --max-mpixel, render seabed.max_image_mpixel)");
  return h;
}

}  // namespace seahold::io
