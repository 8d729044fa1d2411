#include "seahold/io/yaml_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "seahold/core/error.hpp"
#include "seahold/io/image_file.hpp"

namespace seahold::io {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path dir = fs::temp_directory_path() / ("seahold-yaml-file-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = tempDir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

InputError refusal(const fs::path& p) {
  try {
    loadYamlFile(p);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << p << " was accepted";
  return InputError("", "", "", "");
}

TEST(YamlFile, DuplicateKeysAreRefusedWithTheirPath) {
  const InputError e = refusal(write("dup.yaml", "a: 1\nb:\n  c: 1\n  c: 2\n"));
  EXPECT_EQ(e.key(), "b.c");
  EXPECT_NE(std::string(e.what()).find("dup.yaml"), std::string::npos);
  EXPECT_EQ(refusal(write("dup-top.yaml", "duration: 1\nduration: 2\n")).key(), "duration");
  EXPECT_EQ(refusal(write("dup-list.yaml", "faults:\n  - {type: a, type: b}\n")).key(), "faults.0.type");
}

TEST(YamlFile, KeysThatAreListsOrMapsAreRefused) {
  EXPECT_NE(refusal(write("list-key.yaml", "[a, b]: 1\n")).expected().find("plain key"), std::string::npos);
  EXPECT_NE(refusal(write("map-key.yaml", "x:\n  ? {a: 1}\n  : 2\n")).key().find("x"), std::string::npos);
}

TEST(YamlFile, SpecialFilesAreRefusedWithoutBlocking) {
  const fs::path dir = tempDir() / "a-directory";
  fs::create_directories(dir);
  EXPECT_NE(refusal(dir).value().find("directory"), std::string::npos);
  const fs::path fifo = tempDir() / "fifo.yaml";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refusal(fifo).value().find("FIFO"), std::string::npos);  // returns: nothing opened it
  EXPECT_NE(refusal("/dev/null").value().find("device"), std::string::npos);
  const fs::path loop = tempDir() / "loop.yaml";
  fs::remove(loop);
  fs::create_symlink(loop, loop);
  EXPECT_NE(refusal(loop).value().find("loop"), std::string::npos);
  EXPECT_NE(refusal(tempDir() / "missing.yaml").value().find("no such file"), std::string::npos);
}

TEST(YamlFile, ASymlinkToARegularFileIsRead) {
  const fs::path target = write("target.yaml", "a: 1\n");
  const fs::path link = tempDir() / "link.yaml";
  fs::remove(link);
  fs::create_symlink(target, link);
  EXPECT_EQ(loadYamlFile(link)["a"].as<int>(), 1);
}

TEST(YamlFile, FilesOverTheLimitAreRefusedBeforeParsing) {
  const fs::path big = write("big.yaml", "a: 1\n");
  fs::resize_file(big, kMaxYamlBytes + 1);  // sparse: no disk used
  EXPECT_NE(refusal(big).expected().find("4 MiB"), std::string::npos);
  EXPECT_EQ(readInputFile(write("small.txt", "12345"), 5), "12345");
  EXPECT_THROW(readInputFile(write("six.txt", "123456"), 5), InputError);
}

TEST(YamlFile, AnAliasBombIsRefusedByItsExpandedSize) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'h'; ++c)
    text += std::string(1, c) + ": &" + c + " [*" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
            ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + "]\n";
  EXPECT_NE(refusal(write("bomb.yaml", text)).value().find("more than"), std::string::npos);
}

TEST(YamlFile, TopLevelMustBeAMapAndEmptyIsEmpty) {
  EXPECT_TRUE(loadYamlFile(write("empty.yaml", "")).IsMap());
  EXPECT_THROW(loadYamlFile(write("list.yaml", "- 1\n- 2\n")), InputError);
  EXPECT_NE(std::string(refusal(write("syntax.yaml", "a: [1\n")).what()).find("line"), std::string::npos);
}

// ---- image headers ----------------------------------------------------------------------

std::string pngHeader(std::uint32_t w, std::uint32_t h) {
  std::string b("\x89PNG\r\n\x1a\n", 8);
  b += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (std::uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) b += static_cast<char>((v >> s) & 0xFF);
  b += std::string("\x08\x00\x00\x00\x00", 5) + std::string(4, '\0');  // depth 8, grey; CRC not checked
  return b;
}

TEST(ImageFile, HeaderDimensionsAreReadForEachFormat) {
  EXPECT_EQ(parseImageHeader(pngHeader(640, 480), "f", "k").width, 640u);
  EXPECT_EQ(parseImageHeader(pngHeader(640, 480), "f", "k").height, 480u);
  // JPEG: SOI, an APP0 segment, then SOF0 with height 300 and width 400.
  const std::string jpeg = std::string("\xFF\xD8\xFF\xE0\x00\x04\x00\x00\xFF\xC0\x00\x0B\x08\x01\x2C\x01\x90\x01", 18) +
                           std::string(8, '\0');
  const ImageHeader j = parseImageHeader(jpeg, "f", "k");
  EXPECT_EQ(j.format, "jpeg");
  EXPECT_EQ(j.width, 400u);
  EXPECT_EQ(j.height, 300u);
  const ImageHeader p = parseImageHeader("P5\n# comment\n 17 23\n255\n", "f", "k");
  EXPECT_EQ(p.width, 17u);
  EXPECT_EQ(p.height, 23u);
  EXPECT_THROW(parseImageHeader("GIF89a.........................", "f", "k"), InputError);
  EXPECT_THROW(parseImageHeader(std::string("\xFF\xD8\xFF\xDA\x00\x02", 6), "f", "k"), InputError);
}

TEST(ImageFile, AHugeClaimedSizeIsRefusedFromTheHeader) {
  const fs::path huge = write("huge.png", pngHeader(100000, 100000));
  try {
    checkImageFile(huge, "INPUT");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.value(), "100000 x 100000 px");
    EXPECT_EQ(e.key(), "INPUT");
  }
  EXPECT_NO_THROW(checkImageFile(write("ok.png", pngHeader(8000, 8000)), "INPUT"));
  EXPECT_THROW(checkImageFile(write("ok.png", pngHeader(8000, 8000)), "INPUT", 1000), InputError);
  EXPECT_THROW(checkImageFile(write("zero.png", pngHeader(0, 10)), "INPUT"), InputError);
}

}  // namespace
}  // namespace seahold::io
